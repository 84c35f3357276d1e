#!/usr/bin/env bash
# End-to-end tests of the dusk command line. Usage: cli_test.sh DUSK_BINARY SOURCE_DIR CASE
# Each case runs in a fresh scratch directory with its own cache; any failed check exits non-zero.
set -uo pipefail

DUSK=$1
SRC=$2
CASE=$3
WORK=$(mktemp -d /tmp/dusk-cli.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
export DUSK_CACHE="$WORK/cache"
unset XDG_CACHE_HOME

fail() { echo "FAIL [$CASE]: $*" >&2; exit 1; }
# run EXPECTED_RC ARGS...: runs dusk, keeps stdout in out.txt and stderr in err.txt.
run() {
  local expected=$1; shift
  "$DUSK" "$@" >out.txt 2>err.txt
  local rc=$?
  [[ $rc -eq $expected ]] || { cat out.txt err.txt >&2; fail "dusk $* exited $rc, expected $expected"; }
}
contains() { grep -qF -- "$2" "$1" || { echo "--- $1:" >&2; cat "$1" >&2; fail "$1 lacks: $2"; }; }
lacks() { ! grep -qF -- "$2" "$1" || { cat "$1" >&2; fail "$1 should not contain: $2"; }; }
json() { python3 -c "import json,sys; d=json.load(open('$1')); $2" || fail "JSON check failed on $1: $2"; }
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

case_version() {
  run 0 --version
  contains out.txt "dusk $(sed -n 's/^project(dusk VERSION \([0-9.]*\).*/\1/p' "$SRC/CMakeLists.txt")"
}

case_help() {
  run 0 --help
  for word in bake info "Exit codes" "--cache" "--jobs" "--progress" "--json" "2  usage or config error"; do contains out.txt "$word"; done
  run 0 bake --help
  for word in --force --only --export scene; do contains out.txt "$word"; done
  run 0 info --help
  contains out.txt file
}

case_usage_errors() {
  run 2
  contains err.txt "A subcommand is required"
  run 2 bkae
  contains err.txt 'unknown command "bkae" (did you mean "bake"?); commands: bake, info, schema'
  run 2 --cache x bogus
  contains err.txt 'unknown command "bogus"'
  run 2 bake --no-such-flag
  run 2 --progress sometimes bake
  contains err.txt "--progress"
  run 2 bake --jobs 0
  run 2 bake --only sky_dom
  contains err.txt 'no asset "sky_dom" (did you mean "sky_dome"?)'
  run 2 info
  [[ ! -s out.txt ]] || fail "usage errors must not write to stdout"
  [[ ! -e cache ]] || fail "a usage error created the cache"
}

case_config_errors() {
  printf 'seed: 1\nbake:\n  sky:\n    generator: icosphere\n    level: eight\n' > bad.yaml
  run 2 bake bad.yaml
  contains err.txt 'dusk: error: bad.yaml:5:12: bake.sky.level: expected an integer in 0..8, got "eight"'
  printf 'bake:\n  sky:\n    generator: icosphere\n    levle: 3\n' > typo.yaml
  run 2 bake typo.yaml
  contains err.txt 'typo.yaml:4:5: bake.sky.levle: unknown key (did you mean "level"?)'
  printf 'bake:\n  sky: {generator: icosphere}\n  sky: {generator: icosphere}\n' > dup.yaml
  run 2 bake dup.yaml
  contains err.txt 'dup.yaml:3:3: bake.sky: duplicate key'
  : > empty.yaml
  run 2 bake empty.yaml
  contains err.txt 'empty.yaml: the file is empty'
  printf 'bake:\n  sky: {generator: "\xff"}\n' > utf.yaml
  run 2 bake utf.yaml
  contains err.txt 'utf.yaml:2:21: invalid UTF-8'
  run 2 bake missing.yaml
  contains err.txt 'missing.yaml: cannot read the config file'
  [[ ! -e cache ]] || fail "a config error wrote to the cache"
}

case_runtime_errors() {
  run 1 info missing.exr
  contains err.txt "missing.exr"
  echo "hello" > text.exr
  run 1 info text.exr
  contains err.txt "text.exr: not an OpenEXR, Draco (.drc) or glTF binary (.glb) file"
  printf 'DRACO\x02\x02garbage' > bad.drc
  run 1 info bad.drc
  contains err.txt "bad.drc"
  echo "a file" > notadir
  run 1 --cache notadir/cache bake
  contains err.txt "notadir"
}

case_bake_and_cache() {
  run 0 bake
  contains out.txt "sky_dome"
  contains out.txt "baked"
  for col in asset generator key status time size path; do contains out.txt "$col"; done
  run 0 bake
  contains out.txt "cached"
  lacks out.txt " baked "
  run 0 bake --json
  json out.txt "a=d['assets'][0]; assert a['status']=='cached' and a['generator']=='icosphere' and len(a['key'])==32, a"
  json out.txt "import os; assert all(os.path.isfile(f['path']) for f in d['assets'][0]['files'])"
  run 0 --json bake --force
  json out.txt "assert d['assets'][0]['status']=='baked'"
  run 0 bake -q
  [[ ! -s out.txt && ! -s err.txt ]] || fail "-q must print nothing"
  key=$(python3 -c "import json; print(json.load(open('out.txt'))['assets'][0]['key'])" 2>/dev/null || true)
  run 0 bake --json
  key=$(python3 -c "import json; print(json.load(open('out.txt'))['assets'][0]['key'])")
  for ext in drc glb json; do [[ -f cache/icosphere/$key.$ext ]] || fail "cache/icosphere/$key.$ext missing"; done
  json cache/icosphere/$key.json "assert d['key']=='$key' and d['recipe']['generator']=='icosphere' and 'dusk_version' in d and 'baked_at' in d and len(d['files'])==2"
  run 0 --cache other bake
  [[ -d other/icosphere ]] || fail "--cache was not used"
  XDG_CACHE_HOME="$WORK/xdg" DUSK_CACHE= "$DUSK" bake -q || fail "bake with XDG_CACHE_HOME failed"
  [[ -d xdg/dusk/icosphere ]] || fail "XDG_CACHE_HOME/dusk was not used"
  no_temp_files cache
}

case_corrupt_cache() {
  run 0 bake --json
  glb=$(python3 -c "import json; print([f['path'] for f in json.load(open('out.txt'))['assets'][0]['files'] if f['path'].endswith('.glb')][0])")
  good=$(sha256sum "$glb" | cut -d' ' -f1)
  truncate -s 100 "$glb"
  run 0 bake
  contains err.txt "warning: cached file $glb does not match its recorded content hash"
  contains out.txt "baked"
  [[ $(sha256sum "$glb" | cut -d' ' -f1) == "$good" ]] || fail "rebake did not restore the same bytes"
  rm "$glb"
  run 0 bake
  contains err.txt "cached file $glb is missing"
  run 0 bake
  contains out.txt "cached"
  lacks err.txt "warning"
}

case_only_and_jobs() {
  two_assets
  run 0 bake two.yaml --only fine --json
  json out.txt "assert [a['asset'] for a in d['assets']]==['fine'] and d['assets'][0]['status']=='baked'"
  run 0 bake two.yaml --jobs 2 --json
  json out.txt "assert [(a['asset'],a['status']) for a in d['assets']]==[('small','baked'),('fine','cached')], d['assets']"
  run 0 bake two.yaml --only small,fine --json
  json out.txt "assert all(a['status']=='cached' for a in d['assets']) and len(d['assets'])==2"
}

case_export() {
  two_assets
  run 0 bake two.yaml --export exported
  for f in icosphere_l2.drc icosphere_l2.glb icosphere_f12.drc icosphere_f12.glb index.json; do
    [[ -f exported/$f ]] || fail "exported/$f missing"
  done
  json exported/index.json "assert [a['asset'] for a in d['assets']]==['small','fine'] and d['assets'][0]['files'][1]['path']=='icosphere_l2.glb'"
  run 0 info exported/icosphere_l2.glb --json
  json out.txt "assert d['faces']==20*4**2 and d['compression']=='draco' and d['format']=='glb', d"
  run 0 info exported/icosphere_f12.glb --json
  json out.txt "assert d['faces']==20*12*12 and d['compression']=='none' and abs(d['bounds']['max'][1]-1)<1e-3, d"
  run 0 info exported/icosphere_f12.drc
  contains out.txt "faces: $((20 * 12 * 12))"
  contains out.txt "POSITION"
  no_temp_files exported
}

case_info_exr() {
  command -v oiiotool >/dev/null || fail "oiiotool (openimageio-tools) is needed"
  oiiotool --pattern constant:color=0.5,0.25,1 64x32 3 -d half --compression piz --attrib:type=int dusk:seed 7 \
    --attrib dusk:generator test -o a.exr || fail "oiiotool failed"
  oiiotool --pattern constant:color=1 64x32 1 --chnames Y -o b.exr || fail "oiiotool failed"
  oiiotool a.exr b.exr --siappend -o multi.exr || fail "oiiotool failed"
  run 0 info a.exr
  contains out.txt "64x32"
  contains out.txt "piz"
  contains out.txt "dusk:seed = 7"
  contains out.txt "B half, G half, R half"
  run 0 info multi.exr --json
  json out.txt "p=d['parts']; assert len(p)==2 and (p[0]['width'],p[0]['height'])==(64,32) and p[1]['channels']==['Y float'] and p[0]['attributes']['dusk:generator']=='test', p"
}

case_progress() {
  run 0 bake --progress always
  grep -q $'\r' err.txt || fail "--progress always must redraw a live line"
  run 0 bake --progress never
  [[ ! -s err.txt ]] || fail "--progress never must print nothing"
  run 0 bake
  contains err.txt "[1/1] sky_dome cached"
  run 0 bake --json
  contains err.txt "[1/1] sky_dome"
  json out.txt "assert 'assets' in d"
}

case_concurrent() {
  cat > big.yaml <<'YAML'
bake:
  dome:
    generator: icosphere
    level: 7
  grid:
    generator: icosphere
    method: frequency
    frequency: 96
YAML
  for round in 1 2 3; do
    pids=()
    for p in 1 2 3; do
      "$DUSK" bake big.yaml --force --jobs 2 -q >/dev/null 2>"err$p.txt" & pids+=($!)
    done
    "$DUSK" bake big.yaml -q 2>reader.txt || fail "a reader failed during concurrent bakes: $(cat reader.txt)"
    for pid in "${pids[@]}"; do wait "$pid" || fail "a concurrent bake failed (round $round): $(cat err*.txt)"; done
    run 0 bake big.yaml --json
    json out.txt "assert all(a['status']=='cached' for a in d['assets']), d"
    lacks err.txt "warning"
    no_temp_files cache
  done
}

case_schema_docs() {
  run 0 schema --markdown
  python3 - "$SRC/docs/config.md" <<'PY' || fail "docs/config.md is out of date: paste the output of 'dusk schema --markdown' into it"
import sys
doc = open(sys.argv[1]).read()
assert open("out.txt").read() in doc
PY
  run 0 schema --json
  json out.txt "assert any(g['name']=='icosphere' for g in d)"
}

"case_$CASE"
