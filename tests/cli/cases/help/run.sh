# cli.help: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
run 0 --help
for word in bake info "Exit codes" "--cache" "--jobs" "--progress" "--json" "2  usage or config error"; do contains out.txt "$word"; done
run 0 bake --help
for word in --force --only --export scene; do contains out.txt "$word"; done
run 0 info --help
contains out.txt file
