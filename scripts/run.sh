#!/usr/bin/env bash
# Installs what is missing, builds, and runs dusk's main job on the built-in default scene
# (configs/island.yaml): `dusk bake` of every asset, then `dusk render` of the time-lapse into
# ./renders/ (scene-linear EXR frames and sRGB PNG previews). Extra arguments go to dusk render
# (e.g. --frames 0-11 --resolution 480x270 --gl egl).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
dusk="${BUILD_DIR:-build}/cli/dusk"
"$dusk" bake
"$dusk" render "$@"
