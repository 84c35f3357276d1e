# cli.render_grass_water: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# Grass and water: determinism, the camera coming back to the same grass, supersampling against
# shimmer, collapsed grass, the horizon without a seam, and bad grass/water keys.
local grass="$SRC/tests/golden/render_grass/scene.yaml" water="$SRC/tests/golden/render_water/scene.yaml"
bake_section "$grass" > base.yaml
# The same config twice: the same bytes.
for d in one two; do mkdir $d && (cd $d && "$DUSK" render "$grass" --resolution 160x90 --json > run.json) || fail "grass render $d failed"; done
for f in 0 1; do cmp one/renders/grass.$f.exr two/renders/grass.$f.exr || fail "two renders of the grass scene differ (frame $f)"; done
json one/run.json "p=d['per_frame_ms']['passes']; assert {'reflection','sky','terrain','grass','water'} <= set(p), p"
# EGL draws the same grass and water (within the golden thresholds: llvmpipe's JIT edges).
mkdir egl && (cd egl && "$DUSK" render "$grass" --resolution 160x90 --gl egl -q) || fail "EGL grass render failed"
run 0 diff egl/renders one/renders --failpercent 1 --hardfail 1000
# Away and back: frame 2 is at frame 0's pose (same time): the same image, grass included.
{ cat base.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 3
  time: {start: 12.0, end: 12.0}
  output: back/b.#.exr
  terrain: {stride: 1}
  sky: {model: gradient}
  grass: {}
  camera:
    - {frame: 0, position: [-300.0, 53.2, 0.0], look_at: [-280.0, 50.5, 6.0], fov: 55.0}
    - {frame: 1, position: [-100.0, 62.0, 250.0], look_at: [-80.0, 60.0, 256.0], fov: 55.0}
    - {frame: 2, position: [-300.0, 53.2, 0.0], look_at: [-280.0, 50.5, 6.0], fov: 55.0}
YAML
} > back.yaml
run 0 render back.yaml -q
run 0 diff back/b.2.exr back/b.0.exr --fail 0 --failpercent 0 --hardfail 0
run 3 diff back/b.1.exr back/b.0.exr --channels R,G,B
# Collapsed everywhere (the band above the island): exactly the render without grass.
sed 's/  grass: {}/  grass: {min_height: 1000.0}/' back.yaml | sed 's|back/b|none/b|' > none.yaml
sed '/  grass: {}/d' back.yaml | sed 's|back/b|bare/b|' > bare.yaml
run 0 render none.yaml -q --frames 0
run 0 render bare.yaml -q --frames 0
run 0 diff none/b.0.exr bare/b.0.exr --fail 0 --failpercent 0 --hardfail 0
run 3 diff back/b.0.exr bare/b.0.exr --channels R,G,B
# No slope is flat enough for max_slope 0: collapsed everywhere too.
sed 's/  grass: {}/  grass: {max_slope: 0.0}/' back.yaml | sed 's|back/b|flat/b|' > flat.yaml
run 0 render flat.yaml -q --frames 0
run 0 diff flat/b.0.exr bare/b.0.exr --fail 0 --failpercent 0 --hardfail 0
# quads: 1 (single quads instead of stars) is other grass.
sed 's/  grass: {}/  grass: {quads: 1}/' back.yaml | sed 's|back/b|single/b|' > single.yaml
run 0 render single.yaml -q --frames 0
run 3 diff single/b.0.exr back/b.0.exr --channels R,G,B
# Shimmer: a static camera over swaying grass, 0.03 s a frame. Pixels that jump by more than
# 0.1 between frames (blades popping in and out of pixels) stay under 0.6% with 8 samples a
# frame; with 1 sample (the control) there are at least twice as many.
{ cat base.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 8
  time: {start: 12.0, end: 12.00006}
  output: OUT/s.#.exr
  terrain: {stride: 1}
  sky: {model: gradient}
  grass: {box: 50.0}
  camera:
    - {frame: 0, position: [-300.0, 53.2, 0.0], look_at: [-270.0, 51.0, 6.0], fov: 50.0}
    - {frame: 7, position: [-300.0, 53.2, 0.0], look_at: [-270.0, 51.0, 6.0], fov: 50.0}
YAML
} > shimmer.yaml
for n in 1 8; do
  sed "s|OUT|s$n|" shimmer.yaml > s$n.yaml
  run 0 render s$n.yaml -q --samples $n
  for i in $(seq 0 6); do
    "$DUSK" diff s$n/s.$i.exr s$n/s.$((i + 1)).exr --json --channels R,G,B --fail 0.1 --failpercent 100 --hardfail 1e9 > d.json || fail "diff s$n $i"
    python3 -c "import json; print(json.load(open('d.json'))['results'][0]['fail_percent'])"
  done > s$n.txt
done
py grass_does_not_shimmer s1.txt s8.txt || fail "grass shimmers"
# The horizon: sky and sea meet without a seam (the rows either side within 5%).
bake_section "$water" > wbase.yaml
{ cat wbase.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 1
  time: {start: 10.0, end: 10.0}
  output: hz/h.#.exr
  terrain: {stride: 1}
  sky: {model: gradient}
  water: {}
  camera:
    - {frame: 0, position: [2500.0, 12.0, 0.0], look_at: [3500.0, 12.0, 0.0], fov: 50.0}
    - {frame: 1, position: [2500.0, 12.0, 0.0], look_at: [3500.0, 12.0, 0.0], fov: 50.0}
YAML
} > horizon.yaml
run 0 render horizon.yaml -q
for r in 44 45; do oiiotool hz/h.0.exr --ch R,G,B --crop 160x1+0+$r --printstats 2>&1 | sed -n 's/.*Stats Avg: *\([0-9.eE+-]*\) \([0-9.eE+-]*\) \([0-9.eE+-]*\).*/\1 \2 \3/p'; done > rows.txt
py no_horizon_seam rows.txt || fail "a seam at the horizon"
# Grass beyond the finest LOD level's unmorphed range: a warning naming the keys.
sed 's/  terrain: {stride: 1}/  terrain: {stride: 1, lod_distance: 50.0}/' back.yaml > lod.yaml
run 0 render lod.yaml --frames 0 --progress never
contains err.txt "raise terrain.lod_distance"
# Bad keys: exit 2, naming the key and what is allowed.
sed 's/  grass: {}/  grass: {density: 900.0}/' back.yaml > bad.yaml
run 2 render bad.yaml -q
contains err.txt "density"
contains err.txt "at most 4000000"
sed 's/  grass: {}/  grass: {texture: materials}/' back.yaml > bad.yaml
run 2 render bad.yaml -q
contains err.txt "grass_blades"
sed 's/  water: {}/  water: {reflection: 2.0}/' horizon.yaml > bad.yaml
run 2 render bad.yaml -q
contains err.txt "reflection"
no_temp_files back
