# cli.corrupt_cache: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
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
