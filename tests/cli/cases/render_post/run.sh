# cli.render_post: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# The post-process stack: glow (separable = single-pass N², adds light), post depth of field,
# ghosting's recursion over 8 frames, bad effects (the exposure effect is render.exposure now).
local water="$SRC/tests/golden/render_water/scene.yaml"
bake_section "$water" > base.yaml
{ cat base.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 8
  time: {start: 16.9, end: 16.95}
  output: OUT/f.#.exr
  terrain: {stride: 1}
  sky: {model: gradient, clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  water: {}
  post: POST
  camera:
    - {frame: 0, position: [1500.0, 12.0, 150.0], look_at: [0.0, 25.0, 0.0], fov: 50.0}
    - {frame: 7, position: [1500.0, 12.0, 150.0], look_at: [0.0, 25.0, 300.0], fov: 50.0}
YAML
} > post.yaml
variant() {  # variant NAME 'POST LIST' [render options]
  local name=$1 list=$2; shift 2
  sed -e "s|OUT|$name|" -e "s|  post: POST|  post: $list|" post.yaml > $name.yaml
  run 0 render $name.yaml -q "$@"
}
variant none "[]" --frames 0-1
variant glow "[{effect: glow, radius: 6.0, strength: 0.5}]" --frames 0
variant single "[{effect: glow_single, radius: 6.0, strength: 0.5}]" --frames 0
variant weak "[{effect: glow, radius: 6.0, strength: 0.0}]" --frames 0
# The glow adds light around the glint; the separable one is the single-pass one, done in 2N lookups.
run 3 diff glow/f.0.exr none/f.0.exr --channels R,G,B
run 0 diff glow/f.0.exr single/f.0.exr --channels R,G,B --fail 0.002 --failpercent 0 --hardfail 0.01
run 0 diff weak/f.0.exr none/f.0.exr --channels R,G,B --fail 0 --failpercent 0 --hardfail 0
oiiotool glow/f.0.exr --ch R,G,B none/f.0.exr --ch R,G,B --sub --printstats > stats.txt 2>&1
py glow_adds_light stats.txt || fail "the glow takes light away"
# Post depth of field: focused at the screen centre's depth (the island, the report's way), the
# island's rows change little; focused 150 m away, they blur.
variant far "[{effect: depth_of_field, radius: 12.0, range: 2000.0}]" --frames 0
variant near "[{effect: depth_of_field, focus_distance: 150.0, radius: 12.0, range: 2000.0}]" --frames 0
for v in far near; do
  oiiotool $v/f.0.exr --ch R,G,B none/f.0.exr --ch R,G,B --absdiff --crop 80x5+40+42 --printstats 2>&1 |
    sed -n 's/.*Stats Avg: *\([0-9.eE+-]*\) \([0-9.eE+-]*\) \([0-9.eE+-]*\).*/\2/p'
done > dof.txt
py post_dof dof.txt || fail "post depth of field"
# Ghosting over 8 frames of a pan: frame 0 is the plain frame; frame k is (1 - p) frame k + p
# ghost k-1, the report's accumulation texture.
sed -e "s|OUT|plain|" -e "s|  post: POST|  post: []|" post.yaml > plain.yaml
run 0 render plain.yaml -q
sed -e "s|OUT|ghost|" -e "s|  post: POST|  post: [{effect: ghosting, persistence: 0.6}]|" post.yaml > ghost.yaml
run 0 render ghost.yaml --progress never
contains err.txt "depends on the previous frame"
run 0 diff ghost/f.0.exr plain/f.0.exr --channels R,G,B --fail 0 --failpercent 0 --hardfail 0
for k in 1 4 7; do
  oiiotool plain/f.$k.exr --ch R,G,B --mulc 0.4 ghost/f.$((k - 1)).exr --ch R,G,B --mulc 0.6 --add -d half -o expect.$k.exr > /dev/null 2>&1
  run 0 diff ghost/f.$k.exr expect.$k.exr --channels R,G,B --fail 0.004 --failpercent 0.5 --hardfail 0.05
  run 3 diff ghost/f.$k.exr plain/f.$k.exr --channels R,G,B
done
# Exposure is the camera's (render.exposure), not an effect any more.
sed -e "s|OUT|exposure|" -e "s|  post: POST|  post: [{effect: exposure, ev100: 1.0}]|" post.yaml > exposure.yaml
run 2 render exposure.yaml --frames 0
contains err.txt "render.post[0].effect: exposure is the camera's now, not an effect: set render.exposure"
# Edges only darken, and strongly at the island's silhouette; underwater fogs the far sky to the
# water's colour.
variant edges "[{effect: edges, strength: 0.8}]" --frames 0
oiiotool edges/f.0.exr --ch R,G,B none/f.0.exr --ch R,G,B --sub --printstats > stats.txt 2>&1
py edges_darken stats.txt || fail "edges"
variant under "[{effect: underwater, color: [0.02, 0.09, 0.1], visibility: 25.0}]" --frames 0
oiiotool under/f.0.exr --ch R,G,B --crop 20x10+70+0 --printstats > stats.txt 2>&1
py underwater_fogs stats.txt || fail "underwater"
# Bad effects: exit 2 with what is allowed.
sed -e "s|OUT|bad|" -e "s|  post: POST|  post: [{effect: bloom}]|" post.yaml > bad.yaml
run 2 render bad.yaml -q
contains err.txt "glow"
sed -e "s|OUT|bad|" -e "s|  post: POST|  post: [{effect: glow, radus: 3.0}]|" post.yaml > bad.yaml
run 2 render bad.yaml -q
contains err.txt "radius"
