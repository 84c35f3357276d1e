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
# A PLY reader for the interop case (draco_decoder writes binary little-endian PLY).
cat > ply_check.py <<'PY'
import struct
def ply_summary(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    n_vertices = n_faces = 0
    props = 0
    element = None
    for line in header:
        w = line.split()
        if w[:1] == ["element"]:
            element = w[1]
            if element == "vertex": n_vertices = int(w[2])
            if element == "face": n_faces = int(w[2])
        elif w[:1] == ["property"] and element == "vertex":
            assert w[1] == "float", line
            props += 1
    lo = [float("inf")] * 3
    hi = [float("-inf")] * 3
    for i in range(n_vertices):
        xyz = struct.unpack_from("<3f", data, end + i * 4 * props)
        lo = [min(a, b) for a, b in zip(lo, xyz)]
        hi = [max(a, b) for a, b in zip(hi, xyz)]
    return n_vertices, n_faces, lo, hi
PY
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
  contains err.txt 'unknown command "bkae" (did you mean "bake"?); commands: bake, info, render, diff, sun, schema'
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
  contains err.txt "] sky_dome cached"
  run 0 bake --json
  contains err.txt "] sky_dome"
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
  # docs/config.md is exactly what `dusk schema --markdown` prints.
  run 0 schema --markdown
  diff -u "$SRC/docs/config.md" out.txt >docs.diff || { head -40 docs.diff >&2; fail "docs/config.md is out of date: run 'dusk schema --markdown > docs/config.md'"; }
  # The JSON Schema, checked by a real validator (python-jsonschema from PyPI): every scene dusk
  # accepts here passes it, and scenes with an unknown key, a value out of range or a bad type fail.
  run 0 schema --json
  cp out.txt scene.schema.json
  local venv="${DUSK_TEST_VENV:-$HOME/.cache/dusk-test/flip-venv}"
  venv="${venv%/*}/schema-venv"
  if [[ ! -x "$venv/bin/python" ]] || ! "$venv/bin/python" -c "import jsonschema, yaml" 2>/dev/null; then
    rm -rf "$venv"
    if ! { python3 -m venv "$venv" && "$venv/bin/pip" install -q jsonschema==4.23.0 pyyaml; } >pip.log 2>&1; then
      echo "SKIP: cannot install jsonschema from PyPI into $venv: $(tail -1 pip.log)"
      exit 77
    fi
  fi
  local scenes=("$SRC/configs/island.yaml" "$SRC"/tests/golden/*/scene.yaml)
  sed 's/^    level: 5/    levle: 5/' "$SRC/configs/island.yaml" > typo.yaml
  sed 's/^  samples: [0-9]*/  samples: 999/; t; s/^render:/render:\n  samples: 999/' "$SRC/configs/island.yaml" > range.yaml
  sed 's/^render:/render:\n  motion_vectors: "yes"/' "$SRC/configs/island.yaml" > type.yaml
  grep -q levle typo.yaml && grep -q "samples: 999" range.yaml && grep -q '"yes"' type.yaml || fail "could not make the bad scenes"
  for bad in typo range type; do run 2 render "$bad.yaml" --frames 0; done
  "$venv/bin/python" "$SRC/tests/cli/check_schema.py" scene.schema.json "${scenes[@]}" -- typo.yaml range.yaml type.yaml \
    || fail "the JSON Schema disagrees with dusk"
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

case_diff_pairs() {
  make_pairs
  run 0 diff same.exr ref.exr
  contains out.txt "PASS"
  run 0 diff offset_small.exr ref.exr --json
  json out.txt "r=d['results'][0]; assert d['verdict']=='PASS' and abs(r['mean']-0.002)<2e-4 and r['fail_pixels']==0, r"
  run 3 diff offset_big.exr ref.exr
  contains out.txt "FAIL"
  contains out.txt "max error 0.0498"
  run 3 diff onepixel.exr ref.exr --json
  json out.txt "r=d['results'][0]; assert r['fail_pixels']==1 and r['max']['x']==7 and r['max']['y']==3 and abs(r['max']['b'][0]-0.5)<1e-3, r['max']"
  run 0 diff onepixel.exr ref.exr --hardfail 1 --failpercent 0.1
  contains out.txt "WARN"
  run 3 diff box.exr ref.exr --json
  json out.txt "r=d['results'][0]; assert r['fail_pixels']==100 and r['max']['error']<0.012, r"
  run 0 diff box.exr ref.exr --failpercent 10
  contains out.txt "WARN"
  # WARN without any failing pixel (OIIO 2.4's idiff says PASS here).
  run 0 diff offset_small.exr ref.exr --warn 0.001 --json
  json out.txt "r=d['results'][0]; assert d['verdict']=='WARN' and r['fail_pixels']==0 and r['warn_pixels']==1200, r"
  run 3 diff wider.exr ref.exr
  contains out.txt "size mismatch: A is 41x30, B is 40x30"
  run 3 diff rgba.exr ref.exr
  contains out.txt "channel mismatch"
  run 0 diff rgba.exr ref.exr --channels R,G,B
  run 0 diff rgba.exr rgba.exr --alpha ignore --json
  json out.txt "assert d['results'][0]['channels']==['R','G','B']"
  # 8-bit PNG against half EXR: 0.5 quantizes to 128/255, 0.00196 away.
  run 0 diff ref8.png ref.exr --json
  json out.txt "r=d['results'][0]; assert abs(r['max']['error']-abs(128/255-0.5))<1e-4, r['max']"
  run 1 diff missing.exr ref.exr
  contains err.txt "missing.exr"
  echo "not an image" > bad.png
  run 1 diff bad.png ref.exr
  contains err.txt "bad.png"
  run 2 diff ref.exr
  run 2 diff ref.exr ref.exr --fail -1
  run 2 diff ref.exr ref.exr --frames 1-3
  contains err.txt "--frames needs frame patterns"
  run 3 diff offset_big.exr ref.exr --out d.exr
  run 0 info d.exr --json
  json out.txt "p=d['parts'][0]; assert (p['width'],p['height'])==(40,30)"
  run 3 diff offset_big.exr ref.exr --out d.png --metric flip
  [[ -s d.png ]] || fail "no FLIP map written"
}

case_diff_nan() {
  oiiotool --pattern constant:color=0.5,0.5,0.5 8x8 3 -d float -o a.exr
  oiiotool --pattern constant:color=nan,0.5,0.5 1x1 3 a.exr --paste +2+2 -d float -o nan.exr || fail "oiiotool could not make a NaN image"
  oiiotool --pattern constant:color=inf,0.5,0.5 1x1 3 a.exr --paste +2+2 -d float -o inf.exr || fail "oiiotool could not make an Inf image"
  run 3 diff nan.exr a.exr --json
  json out.txt "r=d['results'][0]; assert r['nonfinite']['a_pixels']==1 and r['fail_pixels']==1, r"
  run 0 diff nan.exr nan.exr --json
  json out.txt "r=d['results'][0]; assert r['nonfinite']['a_pixels']>=1 and r['nonfinite']['differing_pixels']==0 and d['verdict']=='PASS', r"
  run 3 diff nan.exr inf.exr --json
  json out.txt "r=d['results'][0]; assert r['nonfinite']=={'a_pixels':1,'b_pixels':1,'differing_pixels':1}, r['nonfinite']"
  run 3 diff nan.exr a.exr
  contains out.txt "NaN/Inf: 1 pixels in A, 0 in B, 1 differing"
}

case_diff_idiff_agreement() {
  command -v idiff >/dev/null || fail "idiff (openimageio-tools) is needed"
  make_pairs
  for pair in "offset_small.exr ref.exr" "offset_big.exr ref.exr" "onepixel.exr ref.exr" "box.exr ref.exr" "noise_blur.exr noise.exr" "ref8.png ref.exr"; do
    set -- $pair
    idiff -v -fail 100 -warn 100 "$1" "$2" > idiff.txt 2>&1
    "$DUSK" diff "$1" "$2" --json > dusk.json
    python3 - "$1" <<'PY' || fail "dusk and idiff disagree on $pair"
import json, re, sys
t = open("idiff.txt").read()
d = json.load(open("dusk.json"))["results"][0]
def num(label):
    m = re.search(label + r"\s*=\s*([-+0-9.eEinf]+)", t)
    assert m, (label, t)
    return float(m.group(1))
checks = [("Mean error", d["mean"]), ("RMS error", d["rms"]), ("Max error", d["max"]["error"])]
if d["rms"] > 0:
    checks.append(("Peak SNR", d["psnr"]))
for label, mine in checks:
    theirs = num(label)
    assert abs(mine - theirs) <= 1e-5 * max(1.0, abs(theirs)) + 2e-6, f"{sys.argv[1]}: {label}: dusk {mine} vs idiff {theirs}"
m = re.search(r"Max error\s*=\s*[-+0-9.e]+ @ \((\d+), (\d+), (\w+)\)", t)
if m and d["max"]["error"] > 0:
    assert (int(m.group(1)), int(m.group(2)), m.group(3)) == (d["max"]["x"], d["max"]["y"], d["max"]["channel"]), (m.groups(), d["max"])
PY
  done
}

case_diff_sequences() {
  mkdir -p renders ref
  for f in 1 2 3 4; do
    oiiotool --pattern constant:color=0.$f,0.2,0.3 16x8 3 -d half -o ref/shot.000$f.exr
    cp ref/shot.000$f.exr renders/shot.000$f.exr
  done
  oiiotool --pattern constant:color=0.9,0.2,0.3 16x8 3 -d half -o renders/shot.0003.exr   # a different frame 3
  rm renders/shot.0004.exr                                                                 # frame 4 missing
  run 3 diff 'renders/shot.####.exr' 'ref/shot.####.exr' --jobs 2
  contains out.txt "FAIL  shot.0003.exr"
  contains out.txt "missing in A: shot.0004.exr"
  contains out.txt "4 frames compared: 2 PASS, 0 WARN, 2 FAIL"
  run 0 diff 'renders/shot.%04d.exr' 'ref/shot.%04d.exr' --frames 1-2 --json
  json out.txt "assert d['mode']=='sequence' and d['summary']=={'total':2,'pass':2,'warn':0,'fail':0}, d['summary']"
  run 3 diff renders ref --json --out diffs
  json out.txt "r={x['name']:x['verdict'] for x in d['results']}; assert r=={'shot.0001.exr':'PASS','shot.0002.exr':'PASS','shot.0003.exr':'FAIL','shot.0004.exr':'FAIL'}, r; assert [x for x in d['results'] if x['name']=='shot.0004.exr'][0]['missing_in']=='A'"
  [[ -f diffs/shot.0003.diff.exr ]] || fail "no difference image for frame 3 in diffs/"
  mkdir extra && cp ref/shot.0001.exr extra/ && cp ref/shot.0001.exr extra/only_here.exr
  run 3 diff extra ref
  contains out.txt "missing in B: only_here.exr"
}

case_diff_flip_agreement() {
  venv="${DUSK_TEST_VENV:-$HOME/.cache/dusk-test/flip-venv}"
  if [[ ! -x "$venv/bin/python" ]] || ! "$venv/bin/python" -c "import flip_evaluator" 2>/dev/null; then
    rm -rf "$venv"
    if ! { python3 -m venv "$venv" && "$venv/bin/pip" install -q flip-evaluator==1.7 numpy; } >pip.log 2>&1; then
      echo "SKIP: cannot install NVIDIA's flip-evaluator from PyPI into $venv: $(tail -1 pip.log)"
      exit 77
    fi
  fi
  make_pairs
  oiiotool --pattern checker:width=6:height=6 72x48 3 -d uint8 -o c1.png
  oiiotool c1.png --addc 0.08,0,0.02 -d uint8 -o c2.png
  oiiotool noise.exr --clamp:min=0:max=1 -d uint8 -o n1.png
  oiiotool noise_blur.exr --clamp:min=0:max=1 -d uint8 -o n2.png
  oiiotool --pattern checker:width=4:height=4:color1=8,4,2:color2=0.01,0.02,0.05 64x64 3 -d half -o h1.exr
  oiiotool h1.exr --addc 0.05,0,0.1 -d half -o h2.exr
  oiiotool noise.exr --mulc 6 -d half -o hn1.exr
  oiiotool noise_blur.exr --mulc 6 -d half -o hn2.exr
  cat > flip_ref.py <<'PY'
import sys, flip_evaluator as flip
m, mean, _ = flip.evaluate(sys.argv[1], sys.argv[2], sys.argv[3], applyMagma=False, parameters={"tonemapper": sys.argv[4]})
print(mean)
PY
  for pair in "c2.png c1.png LDR aces" "n2.png n1.png LDR aces" "h2.exr h1.exr HDR aces" "hn2.exr hn1.exr HDR aces" "h2.exr h1.exr HDR reinhard" "hn2.exr hn1.exr HDR hable"; do
    set -- $pair
    theirs=$("$venv/bin/python" flip_ref.py "$2" "$1" "$3" "$4") || fail "flip-evaluator failed on $pair"
    "$DUSK" diff "$1" "$2" --metric flip --flip-mode "${3,,}" --tonemapper "$4" --flip-fail 1 --fail 1 --hardfail 1 --json > f.json
    python3 -c "
import json; d=json.load(open('f.json'))['results'][0]['flip']; t=float('$theirs')
print('FLIP $pair: dusk %.6f flip-evaluator %.6f' % (d['mean'], t))
assert abs(d['mean'] - t) < 1e-3, (d['mean'], t)" || fail "FLIP means differ on $pair"
  done
}

case_golden_harness() {
  # The golden runner passes on its own references, fails on a changed one and keeps the evidence.
  harness="$SRC/tests/golden/run_golden.sh"
  cp -r "$SRC/tests/golden/star_field" case
  bash "$harness" "$DUSK" star_field case/scene.yaml case/ref "$WORK/g1" > g1.txt 2>&1 || { cat g1.txt; fail "golden run failed on its own references"; }
  sed -i 's/seed: 42/seed: 43/' case/scene.yaml
  if bash "$harness" "$DUSK" star_field case/scene.yaml case/ref "$WORK/g2" > g2.txt 2>&1; then fail "golden run passed on a changed output"; fi
  contains g2.txt "output kept in $WORK/g2/out, difference images in $WORK/g2/diff"
  [[ -f "$WORK/g2/diff/star_field_128.dome.diff.exr" ]] || fail "no difference image kept"
  echo "--fail 0.5" > bad_thresholds.txt
  if bash "$harness" "$DUSK" star_field case/scene.yaml case/ref "$WORK/g3" bad_thresholds.txt > g3.txt 2>&1; then fail "a threshold without a reason was accepted"; fi
  contains g3.txt "has no comment saying why"
  printf -- '--hardfail 1   # stars move with the seed: only the count of failing pixels matters here\n--failpercent 100  # every pixel may differ in this harness test\n' > thresholds.txt
  bash "$harness" "$DUSK" star_field case/scene.yaml case/ref "$WORK/g4" thresholds.txt > g4.txt 2>&1 || { cat g4.txt; fail "thresholds file not applied"; }
  if bash "$harness" "$DUSK" star_field case/scene.yaml case/missing "$WORK/g5" > g5.txt 2>&1; then fail "a case without references passed"; fi
  contains g5.txt "scripts/update-goldens.sh star_field"
}

# Every file dusk writes, read by the reference tools: draco_decoder for .drc, the Khronos glTF
# validator for .glb (plus a decode of its Draco payload), exrheader and OpenImageIO for .exr.
case_interop() {
  cat > interop.yaml <<'YAML'
seed: 5
bake:
  dome: {generator: icosphere, level: 3}
  dome_plain: {generator: icosphere, method: frequency, frequency: 5, glb: uncompressed}
  island: {generator: island_heightmap, size: 128, erosion_iterations: 2}
  normals: {generator: normal_map, heightmap: island, mips: true}
  terrain: {generator: terrain_mesh, heightmap: island, stride: 8}
  terrain_plain: {generator: terrain_mesh, heightmap: island, stride: 16, glb: uncompressed}
  stars: {generator: star_field, size: 64, count: 100, equirect_width: 128, equirect_stars: 500}
  clouds: {generator: cloud_volume, shape_size: 16, shape_cells: 2, detail_size: 8, detail_cells: 2, curl_size: 16}
  clouds_report: {generator: cloud_volume, method: report, size: 16, cells: 4, layers: 2}
  sky: {generator: sky_gradient, width: 32, height: 16}
  materials: {generator: terrain_materials, size: 64}
  grass: {generator: grass_blades, width: 128, height: 64}
  water: {generator: water_normals, size: 16, frames: 4}
YAML
  run 0 bake interop.yaml --export out
  command -v draco_decoder >/dev/null || fail "draco_decoder (package draco) is needed"
  command -v exrheader >/dev/null || fail "exrheader (package openexr) is needed"
  for drc in out/*.drc; do
    draco_decoder -i "$drc" -o "$drc.ply" > decode.log 2>&1 || { cat decode.log; fail "draco_decoder cannot decode $drc"; }
    "$DUSK" info "$drc" --json > info.json
    python3 - "$drc.ply" <<'PY' || fail "draco_decoder and dusk disagree on $drc"
import json, sys
from ply_check import ply_summary
n_vertices, n_faces, lo, hi = ply_summary(sys.argv[1])
d = json.load(open("info.json"))
assert (n_vertices, n_faces) == (d["vertices"], d["faces"]), ((n_vertices, n_faces), d)
for a, b in zip(lo + hi, d["bounds"]["min"] + d["bounds"]["max"]):
    assert abs(a - b) < 1e-3 * max(1.0, abs(b)), (lo, hi, d["bounds"])
PY
  done
  for exr in out/*.exr; do
    exrheader "$exr" > /dev/null 2>&1 || fail "exrheader cannot read $exr"
    idiff -a "$exr" "$exr" > idiff.log 2>&1 || { cat idiff.log; fail "OpenImageIO cannot read every part of $exr"; }
  done
  # glTF: every .glb through the Khronos validator, and each Draco payload through draco_decoder.
  for glb in out/*.glb; do
    python3 - "$glb" <<'PY' || fail "the Draco payload of $glb does not match its accessors"
import json, os, struct, subprocess, sys
from ply_check import ply_summary
data = open(sys.argv[1], "rb").read()
magic, version, length = struct.unpack_from("<III", data, 0)
assert magic == 0x46546C67 and version == 2 and length == len(data)
jlen, jtype = struct.unpack_from("<II", data, 12)
gltf = json.loads(data[20:20 + jlen])
bin_start = 20 + jlen + 8
prim = gltf["meshes"][0]["primitives"][0]
ext = prim.get("extensions", {}).get("KHR_draco_mesh_compression")
if ext is None:
    sys.exit(0)
view = gltf["bufferViews"][ext["bufferView"]]
payload = data[bin_start + view.get("byteOffset", 0): bin_start + view.get("byteOffset", 0) + view["byteLength"]]
drc = sys.argv[1] + ".payload.drc"
open(drc, "wb").write(payload)
subprocess.run(["draco_decoder", "-i", drc, "-o", drc + ".ply"], check=True, capture_output=True)
n_vertices, n_faces, lo, hi = ply_summary(drc + ".ply")
pos = gltf["accessors"][prim["attributes"]["POSITION"]]
assert n_vertices == pos["count"], (n_vertices, pos["count"])
assert n_faces * 3 == gltf["accessors"][prim["indices"]]["count"], n_faces
for a, b in zip(lo + hi, pos["min"] + pos["max"]):
    assert abs(a - b) < 1e-3 * max(1.0, abs(b)), (lo, hi, pos["min"], pos["max"])
PY
  done
  npm_dir="${DUSK_TEST_NPM:-$HOME/.cache/dusk-test/npm}"
  if [[ ! -d "$npm_dir/node_modules/gltf-validator" ]]; then
    if ! command -v npm >/dev/null || ! npm install --silent --no-audit --no-fund --prefix "$npm_dir" gltf-validator@2.0.0-dev.3.10 > npm.log 2>&1; then
      echo "SKIP: the Khronos glTF validator (npm gltf-validator) cannot be installed here: $(tail -1 npm.log 2>/dev/null || echo 'no npm')"
      exit 77
    fi
  fi
  cat > validate.js <<'JS'
const fs = require("fs");
const validator = require(process.argv[2]);
(async () => {
  let bad = 0;
  for (const file of process.argv.slice(3)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)));
    console.log(`${file}: ${report.issues.numErrors} errors, ${report.issues.numWarnings} warnings`);
    for (const m of report.issues.messages) if (m.severity === 0) console.log(`  ${m.code} ${m.pointer || ""} ${m.message}`);
    if (report.issues.numErrors > 0) bad++;
  }
  process.exit(bad ? 1 : 0);
})();
JS
  node validate.js "$npm_dir/node_modules/gltf-validator" out/*.glb > validator.txt 2>&1 || { cat validator.txt; fail "the glTF validator found errors"; }
  cat validator.txt
}

case_diff_multipart() {
  printf 'seed: 1\nbake:\n  c: {generator: cloud_volume, method: report, size: 16, cells: 4, layers: 2, atlas: false}\n' > a.yaml
  sed 's/seed: 1/seed: 2/' a.yaml > b.yaml
  run 0 bake a.yaml --export ea
  run 0 bake b.yaml --export eb
  run 0 diff ea/clouds_report_16.volume.exr ea/clouds_report_16.volume.exr --json
  json out.txt "r=d['results'][0]; assert len(r['parts'])==16 and r['pixels']==16*16*16, r['pixels']"
  run 3 diff ea/clouds_report_16.volume.exr eb/clouds_report_16.volume.exr --json --out d.exr
  json out.txt "r=d['results'][0]; assert r['max']['part'].startswith('slice_') and r['fail_pixels']>0, r['max']"
  run 0 info d.exr --json
  json out.txt "assert len(d['parts'])==16"
  oiiotool --pattern constant:color=0.5 16x16 1 --chnames Y -d half -o one.exr
  run 3 diff ea/clouds_report_16.volume.exr one.exr
  contains out.txt "part mismatch: A has 16 parts"
}

# Same recipe, same bytes: --jobs 1 and --jobs 2 bake identical files.
case_determinism() {
  cat > det.yaml <<'YAML'
seed: 9
bake:
  island: {generator: island_heightmap, size: 128, erosion_iterations: 4}
  normals: {generator: normal_map, heightmap: island}
  terrain: {generator: terrain_mesh, heightmap: island, stride: 8}
  clouds: {generator: cloud_volume, shape_size: 32, shape_cells: 2, detail_size: 16, curl_size: 32}
  report: {generator: cloud_volume, method: report, size: 32, cells: 8, layers: 3}
  stars: {generator: star_field, size: 128, equirect_width: 256}
  materials: {generator: terrain_materials, size: 64}
  grass: {generator: grass_blades, width: 128, height: 64}
  water: {generator: water_normals, size: 32, frames: 8}
  sky: {generator: sky_gradient}
  dome: {generator: icosphere, level: 4}
YAML
  "$DUSK" --cache c1 bake det.yaml --jobs 1 --export e1 -q || fail "bake with --jobs 1 failed"
  "$DUSK" --cache c2 bake det.yaml --jobs 2 --export e2 -q || fail "bake with --jobs 2 failed"
  (cd e1 && sha256sum $(ls | grep -v index.json)) > h1.txt
  (cd e2 && sha256sum $(ls | grep -v index.json)) > h2.txt
  diff h1.txt h2.txt || fail "--jobs changed the bytes of an asset"
  [[ $(wc -l < h1.txt) -ge 15 ]] || fail "expected every asset's files"
  sed 's/seed: 9/seed: 10/' det.yaml > det2.yaml
  "$DUSK" --cache c3 bake det2.yaml --export e3 -q || fail "bake with another seed failed"
  (cd e3 && sha256sum star_field_128.dome.exr island_heightmap_128.exr) > h3.txt
  ! grep -qFf h3.txt h1.txt || fail "another seed gave the same bytes"
}

case_gl_info() {
  run 0 info --gl
  contains out.txt "backend: osmesa"
  contains out.txt "4.5 (Core Profile)"
  run 0 info --gl egl --json
  json out.txt "assert d['backend']=='egl' and '4.5' in d['version'] and d['platform'] in ('surfaceless','device'), d"
  run 2 info --gl vulkan
  contains err.txt "--gl vulkan: expected osmesa or egl"
  run 2 info
  contains err.txt "give a FILE to describe, or --gl"
}

case_sun() {
  # The SPA report's example: Golden, Colorado, 2003-10-17 12:30:30 UTC-7.
  local golden=(sun --lat 39.742476 --lon -105.1786 --elevation 1830.14 --date 2003-10-17 --time 12:30:30 --tz -07:00
                --pressure 820 --temperature 11 --delta-t 67)
  run 0 "${golden[@]}" --json
  json out.txt "assert abs(d['zenith_deg'] - 50.111622) < 1e-5 and abs(d['azimuth_deg'] - 194.340241) < 1e-5, d"
  json out.txt "assert abs(d['elevation_deg'] - 39.888378) < 1e-5 and d['delta_t_source'] == 'given'"
  json out.txt "assert d['sunrise'] == '2003-10-17T06:12:43-07:00', d['sunrise']"
  json out.txt "assert d['solar_noon'].startswith('2003-10-17T11:46:') and d['sunset'].startswith('2003-10-17T17:1'), d"
  json out.txt "ev = [d[k] for k in ('astronomical_dawn','nautical_dawn','civil_dawn','golden_hour_morning_start','sunrise','golden_hour_morning_end','solar_noon','golden_hour_evening_start','sunset','golden_hour_evening_end','civil_dusk','nautical_dusk','astronomical_dusk')]; assert ev == sorted(ev), ev"
  run 0 "${golden[@]}"
  for word in "sunrise" "06:12:43" "solar noon" "civil twilight begins" "golden hour" "azimuth 194.3402°"; do contains out.txt "$word"; done
  # Defaults: ΔT from the model, sea level, noon UTC.
  run 0 sun --lat 51.4779 --lon 0 --date 2026-06-21 --json
  json out.txt "assert d['delta_t_source'].startswith('Espenak') and 60 < d['delta_t_s'] < 90 and d['time'] == '2026-06-21T12:00:00+00:00'"
  json out.txt "assert d['sunrise'].startswith('2026-06-21T03:4') and d['sunset'].startswith('2026-06-21T20:2'), d"
  # Polar day: no sunrise, no sunset, the sun up at midnight.
  run 0 sun --lat 78.2 --lon 15.6 --date 2026-06-21 --time 00:00 --tz +02:00 --json
  json out.txt "assert d['sunrise'] is None and d['sunset'] is None and d['elevation_deg'] > 0 and d['solar_noon'] is not None"
  run 0 sun --lat 78.2 --lon 15.6 --date 2026-06-21 --tz +02:00
  contains out.txt "none (the sun stays up)"
  # Bad input: exit 2 with what is allowed.
  run 2 sun --lat 39 --lon -105 --date 2026-02-30
  contains err.txt "--date 2026-02-30: no such day"
  run 2 sun --lat 39 --lon -105 --date 2026-6-1
  contains err.txt "expected YYYY-MM-DD"
  run 2 sun --lat 39 --lon -105 --date 2026-06-01 --tz 7
  contains err.txt "expected ±HH:MM"
  run 2 sun --lat 39 --lon -105 --date 2026-06-01 --time 25:00
  contains err.txt "hours 0-23"
  run 2 sun --lat 91 --lon -105 --date 2026-06-01
  contains err.txt "--lat"
  run 2 sun --lon -105 --date 2026-06-01
  contains err.txt "--lat is required"
}

case_render() {
  sed 's|output: renders/times.####.exr|output: renders/times.####.exr\n  preview: previews/times.####.png|' "$SRC/tests/golden/render_times/scene.yaml" > scene.yaml
  run 0 render scene.yaml --json
  json out.txt "assert d['frames']==3 and d['skipped']==0 and d['resolution']==[320,180], d"
  for f in 0000 0001 0002; do [[ -f renders/times.$f.exr && -f previews/times.$f.png ]] || fail "frame $f missing"; done
  run 0 info renders/times.0001.exr --json
  json out.txt "p=d['parts'][0]; assert sorted(c.split()[0] for c in p['channels'])==['A','B','G','R','Z'] and p['compression']=='zip' and p['attributes']['dusk:frame']=='1' and abs(float(p['attributes']['dusk:time_of_day'])-18.0)<1e-4, p"
  exrheader renders/times.0001.exr > header.txt
  contains header.txt "worldToCamera"
  contains header.txt "worldToNDC"
  # The same config gives the same bytes.
  mkdir again && (cd again && "$DUSK" render ../scene.yaml -q) || fail "second render failed"
  cmp renders/times.0002.exr again/renders/times.0002.exr || fail "two renders of one config differ"
  cmp previews/times.0000.png again/previews/times.0000.png || fail "two previews of one config differ"
  # OSMesa and EGL agree within the golden thresholds.
  mkdir egl && (cd egl && "$DUSK" render ../scene.yaml --gl egl -q) || fail "EGL render failed"
  run 0 diff egl/renders renders --failpercent 1 --hardfail 1000
  # --resume skips complete frames and redoes a damaged one.
  truncate -s 100 renders/times.0001.exr
  run 0 render scene.yaml --resume --json
  json out.txt "assert d['frames']==1 and d['skipped']==2, d"
  # --samples: jittered samples averaged; one sample is the plain render.
  mkdir aa && (cd aa && "$DUSK" render ../scene.yaml --frames 0 --samples 4 -q && "$DUSK" render ../scene.yaml --frames 2 --samples 1 -q) || fail "--samples render failed"
  cmp aa/renders/times.0002.exr renders/times.0002.exr || fail "--samples 1 is not the plain render"
  run 3 diff aa/renders/times.0000.exr renders/times.0000.exr --json
  json out.txt "r=d['results'][0]; assert 0 < r['fail_percent'] < 30, r['fail_percent']"
  run 0 info aa/renders/times.0000.exr --json
  json out.txt "assert d['parts'][0]['attributes']['dusk:samples']=='4'"
  run 0 render scene.yaml --frames 2 --resolution 64x36 --json
  json out.txt "assert d['frames']==1 and d['resolution']==[64,36], d"
  no_temp_files renders
  # Clouds: without them the noon sky is another image; the wind direction is recorded.
  run 0 info renders/times.0000.exr --json
  json out.txt "assert 'dusk:wind_direction' in d['parts'][0]['attributes']"
  sed 's|, clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6||' scene.yaml > clear.yaml
  mkdir clear && (cd clear && "$DUSK" render ../clear.yaml --frames 0 -q) || fail "render without clouds failed"
  run 3 diff clear/renders/times.0000.exr renders/times.0000.exr --json
  json out.txt "r=d['results'][0]; assert r['fail_percent'] > 5, r['fail_percent']"
}

# Render options: Blinn-Phong specular, a user heightmap file as the terrain, JPEG previews,
# sample progress.
case_render_options() {
  cp "$SRC/tests/golden/render_times/scene.yaml" scene.yaml
  run 0 render scene.yaml --frames 0 -q
  sed 's/  terrain: {stride: 1}/  terrain: {stride: 1, specular: blinn}/' scene.yaml > blinn.yaml
  grep -q "specular: blinn" blinn.yaml || fail "could not make the Blinn scene"
  mkdir b && (cd b && "$DUSK" render ../blinn.yaml --frames 0 -q) || fail "Blinn render failed"
  if cmp -s renders/times.0000.exr b/renders/times.0000.exr; then fail "terrain.specular: blinn changes nothing"; fi
  # Only the highlights change, a little (the island's layers are not very shiny).
  run 0 diff b/renders/times.0000.exr renders/times.0000.exr --json --fail 1e-4 --failpercent 100 --hardfail 0.1
  json out.txt "r=d['results'][0]; assert 0 < r['fail_percent'] < 50, r['fail_percent']"
  sed 's/  terrain: {stride: 1}/  terrain: {stride: 1, specular: metal}/' scene.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "specular"
  contains err.txt "blinn"
  # A user heightmap: a 16-bit PNG ridge, 4 m texels, 0..200 m.
  oiiotool --pattern "fill:topleft=0:topright=1:bottomleft=1:bottomright=0" 256x256 1 --mulc 0.5 \
    --pattern "noise:type=uniform:min=0:max=0.02:seed=3" 256x256 1 --add -d uint16 -o ridge.png > /dev/null 2>&1 || fail "oiiotool ridge"
  cat > mine.yaml <<'YAML'
seed: 5
bake:
  sky_dome: {generator: icosphere, level: 2}
  stars: {generator: star_field, size: 16, count: 10, equirect_width: 64, equirect_stars: 50}
  sky: {generator: sky_gradient}
  mine: {generator: heightmap_file, file: ridge.png, height_scale: 400.0, texel_size: 4.0}
  mine_normals: {generator: normal_map, heightmap: mine}
  materials: {generator: terrain_materials, size: 64}
render:
  resolution: [160, 90]
  frames: 1
  time: {start: 10.0, end: 10.0}
  output: mine/frame.#.exr
  preview: mine/frame.#.jpg
  terrain: {heightmap: mine, normal_map: mine_normals, stride: 1}
  sky: {}
  camera:
    - {frame: 0, position: [-700.0, 450.0, 700.0], look_at: [0.0, 80.0, 0.0], fov: 60.0}
    - {frame: 1, position: [-700.0, 450.0, 700.0], look_at: [0.0, 80.0, 0.0], fov: 60.0}
YAML
  run 0 render mine.yaml --samples 2 --progress always
  contains err.txt "frame 0, sample 2/2"
  [[ $(head -c 2 mine/frame.0.jpg | od -An -tx1 | tr -d ' ') == ffd8 ]] || fail "the .jpg preview is not a JPEG"
  run 0 info mine/frame.0.exr --json
  json out.txt "a=d['parts'][0]['attributes']; assert int(a['dusk:terrain_triangles']) > 0, a"
  # The map fills the middle of the view: terrain there, no sky (looked at).
  oiiotool mine/frame.0.exr --ch Z --crop 40x10+60+45 --printstats > stats.txt 2>&1
  python3 - stats.txt <<'PY' || fail "the user heightmap is not in the frame"
import re, sys
t = open(sys.argv[1]).read()
mx = float(re.search(r"Stats Max: *([0-9.eE+-]+)", t).group(1))
assert mx < 60000, f"sky below the ridge's crest (max Z {mx})"
PY
}

# Grass and water: determinism, the camera coming back to the same grass, supersampling against
# shimmer, collapsed grass, the horizon without a seam, and bad grass/water keys.
case_render_grass_water() {
  local grass="$SRC/tests/golden/render_grass/scene.yaml" water="$SRC/tests/golden/render_water/scene.yaml"
  bake_section "$grass" > base.yaml
  # The same config twice: the same bytes.
  for d in one two; do mkdir $d && (cd $d && "$DUSK" render "$grass" --resolution 160x90 --json > run.json) || fail "grass render $d failed"; done
  for f in 0 1; do cmp one/renders/grass.$f.exr two/renders/grass.$f.exr || fail "two renders of the grass scene differ (frame $f)"; done
  json one/run.json "p=d['per_frame_ms']['passes']; assert {'reflection','sky','terrain','grass','water'} <= set(p), p"
  # EGL draws the same grass and water (within the golden thresholds: llvmpipe's JIT edges).
  mkdir egl && (cd egl && "$DUSK" render "$grass" --resolution 160x90 --gl egl -q) || fail "EGL grass render failed"
  run 0 diff egl/renders one/renders --failpercent 1 --hardfail 1000
  # Away and back: frame 2 is at frame 0's pose (same time): the same image, grass included.
  { cat base.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 3
  time: {start: 12.0, end: 12.0}
  output: back/b.#.exr
  terrain: {stride: 1}
  sky: {}
  grass: {}
  camera:
    - {frame: 0, position: [-300.0, 53.2, 0.0], look_at: [-280.0, 50.5, 6.0], fov: 55.0}
    - {frame: 1, position: [-100.0, 62.0, 250.0], look_at: [-80.0, 60.0, 256.0], fov: 55.0}
    - {frame: 2, position: [-300.0, 53.2, 0.0], look_at: [-280.0, 50.5, 6.0], fov: 55.0}
YAML
  } > back.yaml
  run 0 render back.yaml -q
  run 0 diff back/b.2.exr back/b.0.exr --fail 0 --failpercent 0 --hardfail 0
  run 3 diff back/b.1.exr back/b.0.exr --channels R,G,B
  # Collapsed everywhere (the band above the island): exactly the render without grass.
  sed 's/  grass: {}/  grass: {min_height: 1000.0}/' back.yaml | sed 's|back/b|none/b|' > none.yaml
  sed '/  grass: {}/d' back.yaml | sed 's|back/b|bare/b|' > bare.yaml
  run 0 render none.yaml -q --frames 0
  run 0 render bare.yaml -q --frames 0
  run 0 diff none/b.0.exr bare/b.0.exr --fail 0 --failpercent 0 --hardfail 0
  run 3 diff back/b.0.exr bare/b.0.exr --channels R,G,B
  # No slope is flat enough for max_slope 0: collapsed everywhere too.
  sed 's/  grass: {}/  grass: {max_slope: 0.0}/' back.yaml | sed 's|back/b|flat/b|' > flat.yaml
  run 0 render flat.yaml -q --frames 0
  run 0 diff flat/b.0.exr bare/b.0.exr --fail 0 --failpercent 0 --hardfail 0
  # quads: 1 (single quads instead of stars) is other grass.
  sed 's/  grass: {}/  grass: {quads: 1}/' back.yaml | sed 's|back/b|single/b|' > single.yaml
  run 0 render single.yaml -q --frames 0
  run 3 diff single/b.0.exr back/b.0.exr --channels R,G,B
  # Shimmer: a static camera over swaying grass, 0.03 s a frame. Pixels that jump by more than
  # 0.1 between frames (blades popping in and out of pixels) stay under 0.6% with 8 samples a
  # frame; with 1 sample (the control) there are at least twice as many.
  { cat base.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 8
  time: {start: 12.0, end: 12.00006}
  output: OUT/s.#.exr
  terrain: {stride: 1}
  sky: {}
  grass: {box: 50.0}
  camera:
    - {frame: 0, position: [-300.0, 53.2, 0.0], look_at: [-270.0, 51.0, 6.0], fov: 50.0}
    - {frame: 7, position: [-300.0, 53.2, 0.0], look_at: [-270.0, 51.0, 6.0], fov: 50.0}
YAML
  } > shimmer.yaml
  for n in 1 8; do
    sed "s|OUT|s$n|" shimmer.yaml > s$n.yaml
    run 0 render s$n.yaml -q --samples $n
    for i in $(seq 0 6); do
      "$DUSK" diff s$n/s.$i.exr s$n/s.$((i + 1)).exr --json --channels R,G,B --fail 0.1 --failpercent 100 --hardfail 1e9 > d.json || fail "diff s$n $i"
      python3 -c "import json; print(json.load(open('d.json'))['results'][0]['fail_percent'])"
    done > s$n.txt
  done
  python3 - s1.txt s8.txt <<'PY' || fail "grass shimmers"
import sys
one = [float(x) for x in open(sys.argv[1])]
eight = [float(x) for x in open(sys.argv[2])]
print(f"pixels jumping > 0.1 per frame: 1 sample {max(one):.3f}% at most, mean {sum(one) / 7:.3f}%; 8 samples {max(eight):.3f}% at most, mean {sum(eight) / 7:.3f}%")
assert max(eight) < 0.6, "8 samples still shimmer"
assert sum(one) > 2 * sum(eight), "the control does not shimmer more: the test sees nothing"
PY
  # The horizon: sky and sea meet without a seam (the rows either side within 5%).
  bake_section "$water" > wbase.yaml
  { cat wbase.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 1
  time: {start: 10.0, end: 10.0}
  output: hz/h.#.exr
  terrain: {stride: 1}
  sky: {}
  water: {}
  camera:
    - {frame: 0, position: [2500.0, 12.0, 0.0], look_at: [3500.0, 12.0, 0.0], fov: 50.0}
    - {frame: 1, position: [2500.0, 12.0, 0.0], look_at: [3500.0, 12.0, 0.0], fov: 50.0}
YAML
  } > horizon.yaml
  run 0 render horizon.yaml -q
  for r in 44 45; do oiiotool hz/h.0.exr --ch R,G,B --crop 160x1+0+$r --printstats 2>&1 | sed -n 's/.*Stats Avg: *\([0-9.eE+-]*\) \([0-9.eE+-]*\) \([0-9.eE+-]*\).*/\1 \2 \3/p'; done > rows.txt
  python3 - rows.txt <<'PY' || fail "a seam at the horizon"
import sys
sky, sea = [list(map(float, l.split())) for l in open(sys.argv[1])]
worst = max(abs(a - b) / a for a, b in zip(sky, sea))
print(f"horizon: sky row {sky}, sea row {sea}: {100 * worst:.1f}% apart")
assert worst < 0.05
PY
  # Grass beyond the finest LOD level's unmorphed range: a warning naming the keys.
  sed 's/  terrain: {stride: 1}/  terrain: {stride: 1, lod_distance: 50.0}/' back.yaml > lod.yaml
  run 0 render lod.yaml --frames 0 --progress never
  contains err.txt "raise terrain.lod_distance"
  # Bad keys: exit 2, naming the key and what is allowed.
  sed 's/  grass: {}/  grass: {density: 900.0}/' back.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "density"
  contains err.txt "at most 4000000"
  sed 's/  grass: {}/  grass: {texture: materials}/' back.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "grass_blades"
  sed 's/  water: {}/  water: {reflection: 2.0}/' horizon.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "reflection"
  no_temp_files back
}

# Camera effects, the exact way: motion blur converging over samples, a thin-lens rack focus,
# frames independent of each other, motion-vector AOVs checked against the frames' matrices.
case_render_camera_effects() {
  local water="$SRC/tests/golden/render_water/scene.yaml"
  bake_section "$water" > base.yaml
  # Motion blur converges: a camera pan with a 180° shutter; N = 4, 16, 64 against N = 256.
  { cat base.yaml; cat <<'YAML'
render:
  resolution: [96, 54]
  frames: 3
  time: {start: 12.0, end: 12.05}
  output: OUT/p.#.exr
  motion_blur: {shutter_angle: 180.0}
  terrain: {stride: 1}
  sky: {clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  water: {}
  camera:
    - {frame: 0, position: [-1200.0, 250.0, 1200.0], look_at: [0.0, 30.0, 0.0], fov: 50.0}
    - {frame: 2, position: [-1200.0, 250.0, 1200.0], look_at: [600.0, 30.0, -300.0], fov: 50.0}
YAML
  } > pan.yaml
  for n in 4 16 64 256; do
    sed "s|OUT|pan$n|" pan.yaml > pan$n.yaml
    run 0 render pan$n.yaml -q --frames 1 --samples $n
  done
  for n in 4 16 64; do
    "$DUSK" diff pan$n/p.1.exr pan256/p.1.exr --channels R,G,B --json --failpercent 100 --hardfail 1e9 > d.json || fail "diff pan $n"
    python3 -c "import json; print(json.load(open('d.json'))['results'][0]['rms'])"
  done > rms.txt
  python3 - rms.txt <<'PY' || fail "motion blur does not converge"
import sys
e = [float(x) for x in open(sys.argv[1])]
print(f"motion blur RMS error against 256 samples: N=4 {e[0]:.5f}, N=16 {e[1]:.5f}, N=64 {e[2]:.5f}")
assert e[0] > 1.5 * e[1] > 1.5 * 1.5 * e[2], e
PY
  # The blur is real: one sample of the same frame is far from the 256-sample one.
  run 0 render pan4.yaml -q --frames 1 --samples 1
  run 3 diff pan4/p.1.exr pan256/p.1.exr --channels R,G,B
  # Frame f never depends on frame f-1: 0-5 in one run, or 0-2 and 3-5 in two, give the same bytes.
  sed 's|OUT|split|; s|  frames: 3|  frames: 6|; s|frame: 2,|frame: 5,|' pan.yaml > split.yaml
  mkdir one two
  (cd one && "$DUSK" render ../split.yaml -q --samples 4) || fail "render 0-5 failed"
  (cd two && "$DUSK" render ../split.yaml -q --samples 4 --frames 3-5 && "$DUSK" render ../split.yaml -q --samples 4 --frames 0-2) || fail "split render failed"
  for f in 0 1 2 3 4 5; do cmp one/split/p.$f.exr two/split/p.$f.exr || fail "frame $f differs between one run and two"; done
  # Thin-lens rack focus: focus 8 m -> 80 m over a view along the ground. In each band of the
  # image (4.8 m, 10 m, 117 m away) the sharpness (mean |Laplacian|, against a pinhole render of
  # as many samples) is highest in the frame focused nearest to it, and the band in focus stays sharp.
  { cat base.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 3
  time: {start: 11.0, end: 11.0}
  output: OUT/r.#.exr
  depth_of_field: {f_stop: 0.5, sensor_width: 300.0}
  terrain: {stride: 1, material_scale: 6.0}
  sky: {}
  camera:
    - {frame: 0, position: [-300.0, 54.5, 0.0], look_at: [-260.0, 50.0, 0.0], fov: 40.0, focus: 8.0}
    - {frame: 2, position: [-300.0, 54.5, 0.0], look_at: [-260.0, 50.0, 0.0], fov: 40.0, focus: 80.0}
YAML
  } > rack.yaml
  sed 's|OUT|rack|' rack.yaml > rk.yaml
  sed -e 's|OUT|pin|' -e '/depth_of_field/d' -e 's/, focus: [0-9.]*//' rack.yaml > pin.yaml
  run 0 render rk.yaml -q --samples 32
  run 0 render pin.yaml -q --samples 32 --frames 0
  for band in 160x20+0+70 160x20+0+50 160x20+0+30; do
    z=$(oiiotool pin/r.0.exr --ch Z --crop $band --printstats 2>&1 | sed -n 's/.*Stats Avg: *\([0-9.eE+-]*\).*/\1/p')
    line="$z"
    for img in pin/r.0.exr rack/r.0.exr rack/r.1.exr rack/r.2.exr; do
      line+=" $(oiiotool $img --ch G --laplacian --abs --crop $band --printstats 2>&1 | sed -n 's/.*Stats Avg: *\([0-9.eE+-]*\).*/\1/p')"
    done
    echo "$line"
  done > sharp.txt
  python3 - sharp.txt <<'PY' || fail "the rack focus is not right"
import sys
focus = [8.0, 44.0, 80.0]  # frames 0, 1, 2 (linear between the keys)
for line in open(sys.argv[1]):
    z, pin, *frames = map(float, line.split())
    ratio = [f / pin for f in frames]
    defocus = [abs(1 / F - 1 / z) for F in focus]
    order = sorted(range(3), key=lambda i: defocus[i])
    print(f"band at {z:.1f} m: sharpness vs pinhole {', '.join(f'{r:.2f}' for r in ratio)} for focus {focus}")
    for a, b in zip(order, order[1:]):
        assert ratio[a] >= ratio[b] - 0.03, f"band {z} m: focus {focus[a]} m should be sharper than {focus[b]} m"
    assert ratio[order[-1]] < 0.5, f"band {z} m is not blurred out of focus"
    if defocus[order[0]] < 0.01:
        assert ratio[order[0]] > 0.7, f"band {z} m is not sharp in focus"
PY
  # Motion vectors: Nuke's forward/backward channels, matching the motion computed from the
  # frames' matrices and Z (tests/tools/reproject.cpp --motion), to a small fraction of a pixel.
  [[ -x ${DUSK_TEST_REPROJECT:-} ]] || fail "DUSK_TEST_REPROJECT is not set"
  sed 's|OUT|mv|; s|  motion_blur: {shutter_angle: 180.0}|  motion_vectors: true|' pan.yaml > mv.yaml
  run 0 render mv.yaml -q
  run 0 info mv/p.1.exr --json
  json out.txt "ch=[c.split()[0] for c in d['parts'][0]['channels']]; assert {'forward.u','forward.v','backward.u','backward.v','Z'} <= set(ch), ch"
  "$DUSK_TEST_REPROJECT" --motion mv/p.1.exr mv/p.2.exr > mv.txt || fail "motion check failed"
  read -r mean worst count < mv.txt
  echo "motion vectors vs matrices: mean $mean px, worst $worst px over $count pixels"
  python3 -c "assert $count > 1000 and $mean < 0.05 and $worst < 0.5" || fail "motion vectors are off: mean $mean px, worst $worst px"
  # Blender's names: the same frame as multilayer channels, the Vector pass (previous -> this,
  # this -> next) from the same motion.
  sed 's|  motion_vectors: true|  motion_vectors: true\n  aov_names: blender|; s|mv/p|mvb/p|' mv.yaml > mvb.yaml
  run 0 render mvb.yaml -q --frames 1
  run 0 info mvb/p.1.exr --json
  json out.txt "ch=set(c.split()[0] for c in d['parts'][0]['channels']); assert {'ViewLayer.Combined.R','ViewLayer.Depth.Z','ViewLayer.Vector.X','ViewLayer.Vector.W'} <= ch and 'R' not in ch, ch"
  oiiotool mvb/p.1.exr --ch ViewLayer.Vector.Z,ViewLayer.Vector.W,ViewLayer.Vector.X,ViewLayer.Vector.Y --chnames forward.u,forward.v,backward.u,backward.v -o vb.exr > /dev/null 2>&1
  oiiotool mv/p.1.exr --ch backward.u,backward.v --mulc -1 -o neg.exr > /dev/null 2>&1
  oiiotool mv/p.1.exr --ch forward.u,forward.v neg.exr --chappend -o vn.exr > /dev/null 2>&1
  run 0 diff vb.exr vn.exr --fail 0 --failpercent 0 --hardfail 0
  # Bad keys: exit 2 naming them.
  sed 's/  motion_blur: {shutter_angle: 180.0}/  motion_blur: {shutter_angle: 180.0, shutter: 0.5}/' pan.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "not both"
  sed 's/  depth_of_field: {f_stop: 0.5, sensor_width: 300.0}/  depth_of_field: {f_stop: 0.5, blades: 2}/' rack.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "blades"
  sed '/depth_of_field/d' rack.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "focus needs depth_of_field"
}

# The post-process stack: glow (separable = single-pass N², adds light), post depth of field,
# ghosting's recursion over 8 frames, auto-exposure's key, bad effects.
case_render_post() {
  local water="$SRC/tests/golden/render_water/scene.yaml"
  bake_section "$water" > base.yaml
  { cat base.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 8
  time: {start: 16.9, end: 16.95}
  output: OUT/f.#.exr
  terrain: {stride: 1}
  sky: {clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  water: {}
  post: POST
  camera:
    - {frame: 0, position: [1500.0, 12.0, 150.0], look_at: [0.0, 25.0, 0.0], fov: 50.0}
    - {frame: 7, position: [1500.0, 12.0, 150.0], look_at: [0.0, 25.0, 300.0], fov: 50.0}
YAML
  } > post.yaml
  variant() {  # variant NAME 'POST LIST' [render options]
    local name=$1 list=$2; shift 2
    sed -e "s|OUT|$name|" -e "s|  post: POST|  post: $list|" post.yaml > $name.yaml
    run 0 render $name.yaml -q "$@"
  }
  variant none "[]" --frames 0-1
  variant glow "[{effect: glow, radius: 6.0, strength: 0.5}]" --frames 0
  variant single "[{effect: glow_single, radius: 6.0, strength: 0.5}]" --frames 0
  variant weak "[{effect: glow, radius: 6.0, strength: 0.0}]" --frames 0
  # The glow adds light around the glint; the separable one is the single-pass one, done in 2N lookups.
  run 3 diff glow/f.0.exr none/f.0.exr --channels R,G,B
  run 0 diff glow/f.0.exr single/f.0.exr --channels R,G,B --fail 0.002 --failpercent 0 --hardfail 0.01
  run 0 diff weak/f.0.exr none/f.0.exr --channels R,G,B --fail 0 --failpercent 0 --hardfail 0
  oiiotool glow/f.0.exr --ch R,G,B none/f.0.exr --ch R,G,B --sub --printstats > stats.txt 2>&1
  python3 - stats.txt <<'PY' || fail "the glow takes light away"
import re, sys
t = open(sys.argv[1]).read()
mn = [float(x) for x in re.search(r"Stats Min: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", t).groups()]
mx = [float(x) for x in re.search(r"Stats Max: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", t).groups()]
assert min(mn) > -0.002 and max(mx) > 0.05, (mn, mx)
PY
  # Post depth of field: focused at the screen centre's depth (the island, the report's way), the
  # island's rows change little; focused 150 m away, they blur.
  variant far "[{effect: depth_of_field, radius: 12.0, range: 2000.0}]" --frames 0
  variant near "[{effect: depth_of_field, focus_distance: 150.0, radius: 12.0, range: 2000.0}]" --frames 0
  for v in far near; do
    oiiotool $v/f.0.exr --ch R,G,B none/f.0.exr --ch R,G,B --absdiff --crop 80x5+40+42 --printstats 2>&1 |
      sed -n 's/.*Stats Avg: *\([0-9.eE+-]*\) \([0-9.eE+-]*\) \([0-9.eE+-]*\).*/\2/p'
  done > dof.txt
  python3 - dof.txt <<'PY' || fail "post depth of field"
import sys
far, near = (float(x) for x in open(sys.argv[1]))
print(f"post DoF: the island's rows change by {far:.5f} focused on them, {near:.5f} focused 150 m away")
assert near > 3 * far, (far, near)
PY
  # Ghosting over 8 frames of a pan: frame 0 is the plain frame; frame k is (1 - p) frame k + p
  # ghost k-1, the report's accumulation texture.
  sed -e "s|OUT|plain|" -e "s|  post: POST|  post: []|" post.yaml > plain.yaml
  run 0 render plain.yaml -q
  sed -e "s|OUT|ghost|" -e "s|  post: POST|  post: [{effect: ghosting, persistence: 0.6}]|" post.yaml > ghost.yaml
  run 0 render ghost.yaml --progress never
  contains err.txt "depends on the previous frame"
  run 0 diff ghost/f.0.exr plain/f.0.exr --channels R,G,B --fail 0 --failpercent 0 --hardfail 0
  for k in 1 4 7; do
    oiiotool plain/f.$k.exr --ch R,G,B --mulc 0.4 ghost/f.$((k - 1)).exr --ch R,G,B --mulc 0.6 --add -d half -o expect.$k.exr > /dev/null 2>&1
    run 0 diff ghost/f.$k.exr expect.$k.exr --channels R,G,B --fail 0.004 --failpercent 0.5 --hardfail 0.05
    run 3 diff ghost/f.$k.exr plain/f.$k.exr --channels R,G,B
  done
  # Auto-exposure with instant adaptation brings the log-average luminance to the key.
  variant auto "[{effect: exposure, auto: 1.0, key: 0.18, speed: 0.0}]" --frames 0
  [[ -x ${DUSK_TEST_REPROJECT:-} ]] || fail "DUSK_TEST_REPROJECT is not set"
  key=$("$DUSK_TEST_REPROJECT" --log-average auto/f.0.exr) || fail "log average"
  before=$("$DUSK_TEST_REPROJECT" --log-average none/f.0.exr) || fail "log average"
  echo "auto-exposure: log-average luminance $before -> $key (key 0.18)"
  python3 -c "assert abs($key - 0.18) < 0.01 and abs($before - 0.18) > 0.05" || fail "auto-exposure misses its key ($key)"
  variant manual "[{effect: exposure, ev100: 1.0}]" --frames 0
  oiiotool none/f.0.exr --ch R,G,B --mulc 0.5 -d half -o half.exr > /dev/null 2>&1
  run 0 diff manual/f.0.exr half.exr --channels R,G,B --fail 0.002 --failpercent 0 --hardfail 0.01
  # Edges only darken, and strongly at the island's silhouette; underwater fogs the far sky to the
  # water's colour.
  variant edges "[{effect: edges, strength: 0.8}]" --frames 0
  oiiotool edges/f.0.exr --ch R,G,B none/f.0.exr --ch R,G,B --sub --printstats > stats.txt 2>&1
  python3 - stats.txt <<'PY' || fail "edges"
import re, sys
t = open(sys.argv[1]).read()
mn = [float(x) for x in re.search(r"Stats Min: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", t).groups()]
mx = [float(x) for x in re.search(r"Stats Max: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", t).groups()]
print(f"edges: change {min(mn):.3f} .. {max(mx):.4f}")
assert max(mx) <= 1e-3 and min(mn) < -0.2, (mn, mx)
PY
  variant under "[{effect: underwater, color: [0.02, 0.09, 0.1], visibility: 25.0}]" --frames 0
  oiiotool under/f.0.exr --ch R,G,B --crop 20x10+70+0 --printstats > stats.txt 2>&1
  python3 - stats.txt <<'PY' || fail "underwater"
import re, sys
avg = [float(x) for x in re.search(r"Stats Avg: *([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)", open(sys.argv[1]).read()).groups()]
print(f"underwater: the sky becomes {avg}")
assert all(abs(a - b) < 0.01 for a, b in zip(avg, [0.02, 0.09, 0.1])), avg
PY
  # Bad effects: exit 2 with what is allowed.
  sed -e "s|OUT|bad|" -e "s|  post: POST|  post: [{effect: bloom}]|" post.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "glow"
  sed -e "s|OUT|bad|" -e "s|  post: POST|  post: [{effect: glow, radus: 3.0}]|" post.yaml > bad.yaml
  run 2 render bad.yaml -q
  contains err.txt "radius"
}

# Terrain LOD: no popping in a slow camera dolly.
case_render_lod_popping() {
  # A slow camera dolly (1.5 m a frame, 700 m from the terrain, 40 frames): between consecutive
  # frames, each terrain pixel of the later one is reprojected into the earlier one through the
  # frames' worldToCamera/worldToNDC and Z (tests/tools/reproject.cpp), so the camera's own motion
  # cancels and what remains is the terrain changing under it. No pair may exceed its neighbours'
  # median by more than 0.1 m; the same dolly with the geomorph taken out must (the control).
  [[ -x ${DUSK_TEST_REPROJECT:-} ]] || fail "DUSK_TEST_REPROJECT is not set to tests/tools' dusk_test_reproject"
  sed -n '/^case_render_lod() {/,/^YAML/p' "$SRC/tests/cli/cli_test.sh" | sed '1,2d;$d' > lod_base.yaml
  dolly() {  # dolly DIR [--shader-dir D]
    local dir=$1; shift
    { cat lod_base.yaml; cat <<YAML
render:
  resolution: [240, 160]
  frames: 40
  time: {start: 12.0, end: 12.0}
  output: $dir/f.##.exr
  terrain: {stride: 1, grid: 8, lod_distance: 40.0}
  sky: {}
  camera:
    - {frame: 0, position: [0.0, 220.0, 700.0], look_at: [0.0, 0.0, 0.0], fov: 60.0}
    - {frame: 39, position: [0.0, 200.0, 640.0], look_at: [0.0, 0.0, -60.0], fov: 60.0}
YAML
    } > dolly.yaml
    "$DUSK" render dolly.yaml -q "$@" || fail "dolly render $dir failed"
    for i in $(seq 0 38); do
      "$DUSK_TEST_REPROJECT" $dir/f.$(printf %02d $i).exr $dir/f.$(printf %02d $((i + 1))).exr || fail "reprojection $dir $i failed"
    done > $dir.txt
    [[ $(wc -l < $dir.txt) == 39 ]] || fail "residuals missing for $dir"
    python3 -c "import sys; assert all(int(l.split()[1]) > 10000 for l in open('$dir.txt')), 'too few terrain pixels'" || fail "the dolly sees too little terrain"
  }
  cat > jumps.py <<'PY'
import sys
v = [float(x.split()[0]) for x in open(sys.argv[1])]
jumps = []
for i in range(len(v)):
    nb = sorted(v[max(0, i - 3):i] + v[i + 1:i + 4])
    jumps.append(v[i] - nb[len(nb) // 2])
print("%.4f %d" % (max(jumps), jumps.index(max(jumps))))
PY
  dolly morph
  read -r jump at < <(python3 jumps.py morph.txt)
  echo "geomorphed: largest jump $jump m at frame $at"
  python3 -c "assert $jump < 0.1" || fail "the terrain pops: frame $at changes $jump m more than its neighbours"
  cp -r "$SRC/shaders" nomorph
  sed -i 's/  w.y = k > 0.0 ? mix(fine, meshHeight(t, 2.0 \* s), k) : fine;/  w.y = h;/' nomorph/terrain.vert
  grep -q '  w.y = h;' nomorph/terrain.vert || fail "could not take the geomorph out of shaders/terrain.vert (the test needs updating)"
  dolly plain --shader-dir nomorph
  read -r jump at < <(python3 jumps.py plain.txt)
  echo "without geomorphing: largest jump $jump m at frame $at"
  python3 -c "assert $jump > 0.2" || fail "the test does not see the pops of a terrain without geomorphing ($jump m)"
}

# A UTC timeline with the real sun: the frames' sun is the one `dusk sun` gives for each instant.
case_render_utc() {
  python3 - "$SRC/tests/golden/render_times/scene.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
text = text.replace("  frames: 3\n", "")
text = re.sub(r"  time: .*\n", "  time: {utc_start: 2026-06-21T02:00:00Z, utc_end: 2026-06-21T04:00:00Z, step: 3600}\n", text)
text = re.sub(r"  sun: .*\n", "  sun: {model: spa, latitude: 37.97, longitude: 23.72, elevation: 70.0}\n", text)
text = text.replace("resolution: [320, 180]", "resolution: [64, 36]")
open("utc.yaml", "w").write(text)
open("bad_frames.yaml", "w").write(text.replace("  time:", "  frames: 5\n  time:"))
open("bad_model.yaml", "w").write(text.replace("model: spa", "model: orbit"))
open("bad_utc.yaml", "w").write(text.replace("2026-06-21T04:00:00Z", "2026-06-21 04:00"))
open("bad_key.yaml", "w").write(text.replace("elevation: 70.0", "elevation: 70.0, declination: 3.0"))
PY
  run 0 render utc.yaml --json
  json out.txt "assert d['frames']==3, d"
  for f in 0 1 2; do
    run 0 info renders/times.000$f.exr --json
    cp out.txt info$f.json
    local utc=$(python3 -c "import json; print(json.load(open('info$f.json'))['parts'][0]['attributes']['dusk:utc'])")
    [[ $utc == 2026-06-21T0$((2 + f)):00:00Z ]] || fail "frame $f utc $utc"
    local hh=${utc:11:2} mm=${utc:14:2}
    run 0 sun --lat 37.97 --lon 23.72 --elevation 70 --date 2026-06-21 --time $hh:$mm:00 --tz Z --json
    json out.txt "a=json.load(open('info$f.json'))['parts'][0]['attributes']; assert abs(float(a['dusk:sun_elevation'])-d['elevation_deg'])<1e-3 and abs(float(a['dusk:sun_azimuth'])-d['azimuth_deg'])<1e-3, (a, d['elevation_deg'], d['azimuth_deg'])"
  done
  # Athens at the June solstice: sunrise about 03:02 UTC, so the first frame is before it, the last after.
  json info0.json "assert float(d['parts'][0]['attributes']['dusk:sun_elevation']) < -5"
  json info2.json "assert float(d['parts'][0]['attributes']['dusk:sun_elevation']) > 5"
  run 2 render bad_frames.yaml
  contains err.txt "render.frames: the UTC timeline has 3 frames"
  run 2 render bad_model.yaml
  contains err.txt "render.sun.model: a UTC timeline uses the real sun"
  run 2 render bad_utc.yaml
  contains err.txt "render.time.utc_end: \"2026-06-21 04:00\" is not an ISO 8601 UTC time"
  run 2 render bad_key.yaml
  contains err.txt "render.sun.declination: only for model orbit"
}

case_render_errors() {
  base="$SRC/tests/golden/render_times/scene.yaml"
  sed 's|  terrain: {stride: 1}|  terrain: {heightmap: iland, stride: 1}|' "$base" > missing.yaml
  run 2 render missing.yaml
  contains err.txt 'render.terrain.heightmap: no asset "iland" in the scene'"'"'s bake section (did you mean "island"?)'
  python3 - "$base" <<'PY'
import sys
text = open(sys.argv[1]).read()
i = text.index("  camera:")
open("onekey.yaml", "w").write(text[:i] + "  camera:\n    - {frame: 0, position: [0.0, 100.0, 0.0], look_at: [1.0, 0.0, 0.0]}\n")
open("nan.yaml", "w").write(text[:i] + "  camera:\n    - {frame: 0, position: [.nan, 100.0, 0.0], look_at: [1.0, 0.0, 0.0]}\n    - {frame: 2, position: [0.0, 100.0, 0.0], look_at: [1.0, 0.0, 0.0]}\n")
PY
  run 2 render onekey.yaml
  contains err.txt "render.camera: a camera path needs at least 2 keyframes, got 1"
  run 2 render nan.yaml
  contains err.txt "render.camera[0].position[0]: expected a finite number"
  run 2 render "$base" --frames 5
  contains err.txt "the sequence has frames 0-2"
  echo "a file" > renders
  run 1 render "$base"
  contains err.txt "cannot create the output directory renders"
  [[ -z $(find . -name 'times.*') ]] || fail "a failed render left frames behind"
}

# Terrain LOD: no cracks between patches of different levels (seen from above, through several
# LOD transitions, every pixel is terrain: no sky shows through).
case_render_lod() {
  cat > lod_base.yaml <<'YAML'
seed: 4
bake:
  sky_dome: {generator: icosphere, level: 2}
  stars: {generator: star_field, size: 16, count: 10, equirect_width: 64, equirect_stars: 100}
  sky: {generator: sky_gradient}
  island: {generator: island_heightmap, size: 512, texel_size: 4.0, height: 250.0, radius: 1.4, falloff: 0.3}
  island_normals: {generator: normal_map, heightmap: island}
  materials: {generator: terrain_materials, size: 64}
YAML
  { cat lod_base.yaml; cat <<'YAML'
render:
  resolution: [240, 160]
  frames: 1
  time: {start: 12.0, end: 12.0}
  output: top/top.####.exr
  terrain: {stride: 1, grid: 8, lod_distance: 25.0}
  sky: {}
  camera:
    - {frame: 0, position: [0.0, 380.0, 0.0], look_at: [0.0, 0.0, 1.0], fov: 60.0}
    - {frame: 1, position: [0.0, 380.0, 0.0], look_at: [0.0, 0.0, 1.0], fov: 60.0}
YAML
  } > top.yaml
  run 0 render top.yaml
  oiiotool top/top.0000.exr --ch Z --printstats > stats.txt 2>&1 || fail "oiiotool cannot read the frame"
  python3 - <<'PY' || fail "the sky shows through the terrain seen from above (a crack)"
import re
t = open("stats.txt").read()
m = re.search(r"Stats Max:\s*([0-9.eE+-]+)", t)
assert m and float(m.group(1)) < 60000, t
PY
  run 0 info top/top.0000.exr --json
  json out.txt "a=d['parts'][0]['attributes']; assert int(a['dusk:terrain_patches']) > 20, a"
}

"case_$CASE"
