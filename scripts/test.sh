#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (ctest: unit and CLI tests).
# Ends with a one-line summary; exits non-zero when anything fails.
#   scripts/test.sh [ctest arguments, e.g. -L cli or -R Store]
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
scripts/deps.sh
scripts/build.sh -DDUSK_BUILD_TESTS=ON
log=$(mktemp)
trap 'rm -f "$log"' EXIT
set +e
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j "${JOBS:-$(nproc)}" "$@" >"$log" 2>&1
rc=$?
set -e
grep -vE '^\s*(Start|[0-9]+/[0-9]+ Test)|Passed|^Internal ctest|^Test project' "$log" | sed '/^$/N;/^\n$/D' || true
summary=$(grep -E 'tests passed, [0-9]+ tests? failed' "$log" || echo "ctest produced no summary")
echo "dusk tests: ${summary} ($(( $(date +%s) - start )) s)"
exit $rc
