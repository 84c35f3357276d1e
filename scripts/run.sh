#!/usr/bin/env bash
# Installs what is missing, builds, and runs dusk's main job on the built-in default scene
# (configs/island.yaml): `dusk bake`. Extra arguments go to dusk bake (e.g. --export out).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
"${BUILD_DIR:-build}/cli/dusk" bake "$@"
