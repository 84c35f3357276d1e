# The CLI tests' shell helpers, sourced by tests/cli/harness.sh before a case's run.sh.
#   run RC ARGS...         runs dusk with ARGS, stdout in out.txt, stderr in err.txt; fails unless it exits RC
#   contains FILE TEXT     FILE holds TEXT;  lacks FILE TEXT: it does not
#   json FILE EXPR         the Python expression (statements) EXPR holds for d, FILE's JSON
#   py CHECK ARGS...       a check of tests/cli/dusk_test.py
#   record FILE            appends the last run's command and FILE to case.log, which the harness
#                          compares with the case's ref/case.log
#   at_exit COMMAND        runs COMMAND when the case ends, passed or not (unmounts)
#   fail MESSAGE           fails the case
fail() { echo "FAIL [$CASE]: $*" >&2; exit 1; }
run() {
  local expected=$1; shift
  LAST_RUN="dusk $* (exit $expected)"
  "$DUSK" "$@" >out.txt 2>err.txt
  local rc=$?
  [[ $rc -eq $expected ]] || { cat out.txt err.txt >&2; fail "dusk $* exited $rc, expected $expected"; }
}
contains() { grep -qF -- "$2" "$1" || { echo "--- $1:" >&2; cat "$1" >&2; fail "$1 lacks: $2"; }; }
lacks() { ! grep -qF -- "$2" "$1" || { cat "$1" >&2; fail "$1 should not contain: $2"; }; }
py() { python3 "$TESTS/dusk_test.py" "$@"; }
json() { py json "$1" "$2" || fail "JSON check failed on $1: $2"; }
at_exit() { CLEANUPS+=("$*"); }
record() { { echo "\$ $LAST_RUN: $1"; cat "$1"; } >> case.log; }
# The scene file's bake part (everything before its render section).
bake_section() { sed -n '1,/^render:/p' "$1" | sed '$d'; }
no_temp_files() { [[ -z $(find "$1" -name '.*.tmp-*' 2>/dev/null) ]] || fail "temp files left in $1"; }

two_assets() {
  cat > two.yaml <<'YAML'
seed: 3
bake:
  small:
    generator: icosphere
    level: 2
  fine:
    generator: icosphere
    method: frequency
    frequency: 12
    glb: uncompressed
YAML
}

# Image pairs for the diff cases: a reference and variants with known differences (oiiotool).
make_pairs() {
  command -v oiiotool >/dev/null || fail "oiiotool (openimageio-tools) is needed"
  oiiotool --pattern constant:color=0.5,0.5,0.5 40x30 3 -d half -o ref.exr
  oiiotool ref.exr -o same.exr
  oiiotool ref.exr --addc 0.002,0.002,0.002 -d half -o offset_small.exr     # under --fail
  oiiotool ref.exr --addc 0.05,0,0 -d half -o offset_big.exr                 # over everything
  oiiotool --pattern constant:color=1,1,1 1x1 3 ref.exr --paste +7+3 -d half -o onepixel.exr
  oiiotool --pattern constant:color=0.506,0.506,0.506 10x10 3 ref.exr --paste +5+5 -d half -o box.exr
  oiiotool --pattern constant:color=0.5,0.5,0.5 41x30 3 -d half -o wider.exr
  oiiotool --pattern constant:color=0.5,0.5,0.5,1 40x30 4 -d half -o rgba.exr
  oiiotool --pattern constant:color=0.5,0.5,0.5 40x30 3 -d uint8 -o ref8.png
  oiiotool --pattern noise:type=gaussian:mean=0.5:stddev=0.15:seed=3 64x48 3 -d float -o noise.exr
  oiiotool noise.exr --blur 3x3 -d float -o noise_blur.exr
}
