#!/usr/bin/env bash
# Configures and builds dusk. Release by default; ccache when present.
#   scripts/build.sh [extra cmake -D options]   env: BUILD_DIR (default build), BUILD_TYPE, JOBS
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
args=(-S . -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}")
if command -v ninja >/dev/null; then args+=(-G Ninja); fi
if command -v ccache >/dev/null; then args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
if [[ ! -f "$build_dir/build.ninja" && ! -f "$build_dir/Makefile" ]]; then
  cmake "${args[@]}" "$@" >/dev/null
elif [[ $# -gt 0 ]]; then
  cmake -B "$build_dir" "$@" >/dev/null
fi
cmake --build "$build_dir" --parallel "${JOBS:-$(nproc)}"
