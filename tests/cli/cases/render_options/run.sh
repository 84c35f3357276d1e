# cli.render_options: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# Render options: Blinn-Phong specular, a user heightmap file as the terrain, JPEG previews,
# sample progress.
run 0 render scene.yaml --frames 0 -q
mkdir b && (cd b && "$DUSK" render ../blinn.yaml --frames 0 -q) || fail "Blinn render failed"
if cmp -s renders/times.0000.exr b/renders/times.0000.exr; then fail "terrain.specular: blinn changes nothing"; fi
# Only the highlights change, a little (the island's layers are not very shiny).
run 0 diff b/renders/times.0000.exr renders/times.0000.exr --json --fail 1e-4 --failpercent 100 --hardfail 0.1
json out.txt "r=d['results'][0]; assert 0 < r['fail_percent'] < 50, r['fail_percent']"
run 2 render bad.yaml -q
contains err.txt "specular"
contains err.txt "blinn"
# A user heightmap: a 16-bit PNG ridge, 4 m texels, 0..200 m.
oiiotool --pattern "fill:topleft=0:topright=1:bottomleft=1:bottomright=0" 256x256 1 --mulc 0.5 \
  --pattern "noise:type=uniform:min=0:max=0.02:seed=3" 256x256 1 --add -d uint16 -o ridge.png > /dev/null 2>&1 || fail "oiiotool ridge"
cat > mine.yaml <<'YAML'
seed: 5
bake:
  sky_dome: {generator: icosphere, level: 2}
  stars: {generator: star_field, size: 16, count: 10, equirect_width: 64, equirect_stars: 50}
  sky: {generator: sky_gradient}
  mine: {generator: heightmap_file, file: ridge.png, height_scale: 400.0, texel_size: 4.0}
  mine_normals: {generator: normal_map, heightmap: mine}
  materials: {generator: terrain_materials, size: 64}
render:
  resolution: [160, 90]
  frames: 1
  time: {start: 10.0, end: 10.0}
  output: mine/frame.#.exr
  preview: mine/frame.#.jpg
  terrain: {heightmap: mine, normal_map: mine_normals, stride: 1}
  sky: {model: gradient}
  camera:
    - {frame: 0, position: [-700.0, 450.0, 700.0], look_at: [0.0, 80.0, 0.0], fov: 60.0}
    - {frame: 1, position: [-700.0, 450.0, 700.0], look_at: [0.0, 80.0, 0.0], fov: 60.0}
YAML
run 0 render mine.yaml --samples 2 --progress always
contains err.txt "frame 0, sample 2/2"
[[ $(head -c 2 mine/frame.0.jpg | od -An -tx1 | tr -d ' ') == ffd8 ]] || fail "the .jpg preview is not a JPEG"
run 0 info mine/frame.0.exr --json
json out.txt "a=d['parts'][0]['attributes']; assert int(a['dusk:terrain_triangles']) > 0, a"
# The map fills the middle of the view: terrain there, no sky (looked at).
oiiotool mine/frame.0.exr --ch Z --crop 40x10+60+45 --printstats > stats.txt 2>&1
py heightmap_in_frame stats.txt || fail "the user heightmap is not in the frame"
