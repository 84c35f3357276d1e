# cli.progress: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
run 0 bake --progress always
grep -q $'\r' err.txt || fail "--progress always must redraw a live line"
run 0 bake --progress never
[[ ! -s err.txt ]] || fail "--progress never must print nothing"
run 0 bake
contains err.txt "] sky_dome cached"
run 0 bake --json
contains err.txt "] sky_dome"
json out.txt "assert 'assets' in d"
