#!/usr/bin/env bash
# Runs one end-to-end case of the dusk command line, OpenImageIO-testsuite style:
#   harness.sh DUSK_BINARY SOURCE_DIR CASE
# A case is the folder tests/cli/cases/CASE: run.sh (its commands and checks, with the helpers of
# tests/cli/lib.sh), its fixtures (scenes, scripts: every other file there, copied into a fresh
# scratch directory where it runs with its own cache) and, optionally, ref/case.log: what its
# `record` calls must have logged, compared exactly. Exit 0: passed; 77: skipped (the case says
# why); anything else: failed.
set -uo pipefail

DUSK=$(realpath "$1")
SRC=$(realpath "$2")
CASE=$3
TESTS="$SRC/tests/cli"
CASE_DIR="$TESTS/cases/$CASE"
[[ -f "$CASE_DIR/run.sh" ]] || { echo "harness: no case $CASE (no $CASE_DIR/run.sh)" >&2; exit 2; }
WORK=$(mktemp -d /tmp/dusk-cli.XXXXXX)
CLEANUPS=()  # what a case asked to undo when it ends (at_exit in lib.sh), then the scratch folder
trap 'for c in "${CLEANUPS[@]}"; do eval "$c"; done; rm -rf "$WORK"' EXIT
cd "$WORK"
find "$CASE_DIR" -maxdepth 1 -type f ! -name run.sh -exec cp {} . \;
export DUSK_CACHE="$WORK/cache"
unset XDG_CACHE_HOME
source "$TESTS/lib.sh"

run_case() { source "$CASE_DIR/run.sh"; }
run_case
if [[ -f "$CASE_DIR/ref/case.log" ]]; then
  diff -u "$CASE_DIR/ref/case.log" case.log > case.diff || { cat case.diff >&2; fail "case.log differs from ref/case.log"; }
fi
exit 0
