# cli.version: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
run 0 --version
contains out.txt "dusk $(sed -n 's/^project(dusk VERSION \([0-9.]*\).*/\1/p' "$SRC/CMakeLists.txt")"
