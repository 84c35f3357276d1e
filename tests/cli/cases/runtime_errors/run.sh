# cli.runtime_errors: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
run 1 info missing.exr
contains err.txt "missing.exr"
echo "hello" > text.exr
run 1 info text.exr
contains err.txt "text.exr: not an image, Draco (.drc) or glTF binary (.glb) file"
printf 'DRACO\x02\x02garbage' > bad.drc
run 1 info bad.drc
contains err.txt "bad.drc"
echo "a file" > notadir
run 1 --cache notadir/cache bake
contains err.txt "notadir"
