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
# A manifest corrupted into bytes that are not UTF-8: the warning quotes them escaped (\xHH), so
# stderr stays UTF-8 text.
manifest=$(ls cache/icosphere/*.json | head -1)
printf '{"files\xff\xfe\x1b[2J' > "$manifest"
run 0 bake
contains err.txt 'last read: '"'"'"files\xff'"'"
python3 -c "open('err.txt', encoding='utf-8').read()" || fail "stderr is not UTF-8"
contains out.txt "baked"
