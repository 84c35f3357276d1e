#!/usr/bin/env bash
# Renders the README's gallery into docs/gallery/ (small PNG previews through OpenColorIO):
# stills of the default island under the physical sky (auto exposure) at dawn, noon, sunset, in
# civil twilight (the Earth's shadow) and at night, on a hazy afternoon, close-ups of grass, water
# and the mountains, and a contact sheet of the default dawn-to-night time-lapse.
#   scripts/gallery.sh            env: SAMPLES (default 8), BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh >/dev/null
dusk=$(realpath "${BUILD_DIR:-build}/cli/dusk")
out=docs/gallery
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
# The default scene's bake section, then one render section per still.
sed -n '1,/^render:/p' configs/island.yaml | sed '$d' > "$tmp/base.yaml"
still() {  # still NAME HOURS "x, y, z" "x, y, z" FOV [extra render keys] [atmosphere preset]
  local name=$1 hours=$2 eye=$3 target=$4 fov=$5 extra=${6:-} preset=${7:-clear}
  { sed "s/^  preset: clear/  preset: $preset/" "$tmp/base.yaml"; cat <<YAML
render:
  resolution: [480, 270]
  samples: ${SAMPLES:-8}
  frames: 1
  time: {start: $hours, end: $hours}
  output: $tmp/$name.#.exr
  preview: $tmp/$name.#.png
  sun: {latitude: 35.0, declination: 12.0}
  terrain: {heightmap: island, normal_map: island_normals, materials: materials, stride: 2, grid: 32, lod_distance: 300.0}
  grass: {}
  water: {}
  sky: {clouds: clouds, cloud_height: 1500.0, cloud_scale: 6000.0, cloud_cover: 0.62}
$extra
  camera:
    - {frame: 0, position: [$eye], look_at: [$target], fov: $fov}
    - {frame: 1, position: [$eye], look_at: [$target], fov: $fov}
YAML
  } > "$tmp/$name.yaml"
  "$dusk" render "$tmp/$name.yaml" -q --progress never
  cp "$tmp/$name.0.png" "$out/$name.png"
  echo "gallery: $out/$name.png"
}
still dawn 5.9 "-1500.0, 140.0, 1200.0" "0.0, 20.0, 0.0" 50.0
still noon 12.0 "-900.0, 420.0, 900.0" "0.0, 0.0, 0.0" 50.0
still sunset 18.4 "1300.0, 60.0, 900.0" "0.0, 30.0, 0.0" 45.0
still twilight 19.1 "-1300.0, 60.0, -900.0" "0.0, 120.0, 0.0" 55.0
still hazy 15.5 "900.0, 300.0, 1300.0" "0.0, 60.0, 0.0" 50.0 "" hazy
still night 22.5 "-1200.0, 80.0, 1200.0" "0.0, 160.0, 0.0" 60.0
still grass 9.5 "-300.0, 71.8, 300.0" "-280.0, 70.5, 280.0" 55.0 "  depth_of_field: {f_stop: 2.0, focus_distance: 6.0}"
still water 17.2 "1400.0, 14.0, 200.0" "0.0, 25.0, 0.0" 45.0
still mountains 15.0 "650.0, 110.0, -650.0" "180.0, 80.0, -220.0" 50.0 "  post: [{effect: glow, radius: 6.0, strength: 0.25}]"
# The time-lapse: the default scene's 48 frames, small, 8 a row.
(cd "$tmp" && "$dusk" render --resolution 240x135 -q --progress never)
oiiotool "$tmp"/renders/island.00{0,1,2,3,4}?.png --mosaic 8x6 --resize 960x405 -o "$out/timelapse.png" >/dev/null
echo "gallery: $out/timelapse.png"
