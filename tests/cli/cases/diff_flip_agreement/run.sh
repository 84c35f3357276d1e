# cli.diff_flip_agreement: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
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
for pair in "c2.png c1.png LDR aces" "n2.png n1.png LDR aces" "h2.exr h1.exr HDR aces" "hn2.exr hn1.exr HDR aces" "h2.exr h1.exr HDR reinhard" "hn2.exr hn1.exr HDR hable"; do
  set -- $pair
  theirs=$("$venv/bin/python" "$TESTS/dusk_test.py" flip_ref "$2" "$1" "$3" "$4") || fail "flip-evaluator failed on $pair"
  "$DUSK" diff "$1" "$2" --metric flip --flip-mode "${3,,}" --tonemapper "$4" --flip-fail 1 --fail 1 --hardfail 1 --json > f.json
  python3 -c "
import json; d=json.load(open('f.json'))['results'][0]['flip']; t=float('$theirs')
print('FLIP $pair: dusk %.6f flip-evaluator %.6f' % (d['mean'], t))
assert abs(d['mean'] - t) < 1e-3, (d['mean'], t)" || fail "FLIP means differ on $pair"
done
