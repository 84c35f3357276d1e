# cli.render_camera_effects: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# Camera effects, the exact way: motion blur converging over samples, a thin-lens rack focus,
# frames independent of each other, motion-vector AOVs checked against the frames' matrices.
local water="$SRC/tests/golden/render_water/scene.yaml"
bake_section "$water" > base.yaml
# Motion blur converges: a camera pan with a 180° shutter; N = 4, 16, 64 against N = 256.
{ cat base.yaml; cat <<'YAML'
render:
  resolution: [96, 54]
  frames: 3
  time: {start: 12.0, end: 12.05}
  output: OUT/p.#.exr
  motion_blur: {shutter_angle: 180.0}
  terrain: {stride: 1}
  sky: {model: gradient, clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  water: {}
  camera:
    - {frame: 0, position: [-1200.0, 250.0, 1200.0], look_at: [0.0, 30.0, 0.0], fov: 50.0}
    - {frame: 2, position: [-1200.0, 250.0, 1200.0], look_at: [600.0, 30.0, -300.0], fov: 50.0}
YAML
} > pan.yaml
for n in 4 16 64 256; do
  sed "s|OUT|pan$n|" pan.yaml > pan$n.yaml
  run 0 render pan$n.yaml -q --frames 1 --samples $n
done
for n in 4 16 64; do
  "$DUSK" diff pan$n/p.1.exr pan256/p.1.exr --channels R,G,B --json --failpercent 100 --hardfail 1e9 > d.json || fail "diff pan $n"
  python3 -c "import json; print(json.load(open('d.json'))['results'][0]['rms'])"
done > rms.txt
py motion_blur_converges rms.txt || fail "motion blur does not converge"
# The blur is real: one sample of the same frame is far from the 256-sample one.
run 0 render pan4.yaml -q --frames 1 --samples 1
run 3 diff pan4/p.1.exr pan256/p.1.exr --channels R,G,B
# Frame f never depends on frame f-1: 0-5 in one run, or 0-2 and 3-5 in two, give the same bytes.
sed 's|OUT|split|; s|  frames: 3|  frames: 6|; s|frame: 2,|frame: 5,|' pan.yaml > split.yaml
mkdir one two
(cd one && "$DUSK" render ../split.yaml -q --samples 4) || fail "render 0-5 failed"
(cd two && "$DUSK" render ../split.yaml -q --samples 4 --frames 3-5 && "$DUSK" render ../split.yaml -q --samples 4 --frames 0-2) || fail "split render failed"
for f in 0 1 2 3 4 5; do cmp one/split/p.$f.exr two/split/p.$f.exr || fail "frame $f differs between one run and two"; done
# Thin-lens rack focus: focus 8 m -> 80 m over a view along the ground. In each band of the
# image (4.8 m, 10 m, 117 m away) the sharpness (mean |Laplacian|, against a pinhole render of
# as many samples) is highest in the frame focused nearest to it, and the band in focus stays sharp.
{ cat base.yaml; cat <<'YAML'
render:
  resolution: [160, 90]
  frames: 3
  time: {start: 11.0, end: 11.0}
  output: OUT/r.#.exr
  depth_of_field: {f_stop: 0.5, sensor_width: 300.0}
  terrain: {stride: 1, material_scale: 6.0}
  sky: {model: gradient}
  camera:
    - {frame: 0, position: [-300.0, 54.5, 0.0], look_at: [-260.0, 50.0, 0.0], fov: 40.0, focus: 8.0}
    - {frame: 2, position: [-300.0, 54.5, 0.0], look_at: [-260.0, 50.0, 0.0], fov: 40.0, focus: 80.0}
YAML
} > rack.yaml
sed 's|OUT|rack|' rack.yaml > rk.yaml
sed -e 's|OUT|pin|' -e '/depth_of_field/d' -e 's/, focus: [0-9.]*//' rack.yaml > pin.yaml
run 0 render rk.yaml -q --samples 32
run 0 render pin.yaml -q --samples 32 --frames 0
for band in 160x20+0+70 160x20+0+50 160x20+0+30; do
  z=$(oiiotool pin/r.0.exr --ch Z --crop $band --printstats 2>&1 | sed -n 's/.*Stats Avg: *\([0-9.eE+-]*\).*/\1/p')
  line="$z"
  for img in pin/r.0.exr rack/r.0.exr rack/r.1.exr rack/r.2.exr; do
    line+=" $(oiiotool $img --ch G --laplacian --abs --crop $band --printstats 2>&1 | sed -n 's/.*Stats Avg: *\([0-9.eE+-]*\).*/\1/p')"
  done
  echo "$line"
done > sharp.txt
py rack_focus sharp.txt || fail "the rack focus is not right"
# Motion vectors: Nuke's forward/backward channels, matching the motion computed from the
# frames' matrices and Z (tests/tools/reproject.cpp --motion), to a small fraction of a pixel.
[[ -x ${DUSK_TEST_REPROJECT:-} ]] || fail "DUSK_TEST_REPROJECT is not set"
sed 's|OUT|mv|; s|  motion_blur: {shutter_angle: 180.0}|  motion_vectors: true|' pan.yaml > mv.yaml
run 0 render mv.yaml -q
run 0 info mv/p.1.exr --json
json out.txt "ch=[c.split()[0] for c in d['parts'][0]['channels']]; assert {'forward.u','forward.v','backward.u','backward.v','Z'} <= set(ch), ch"
"$DUSK_TEST_REPROJECT" --motion mv/p.1.exr mv/p.2.exr > mv.txt || fail "motion check failed"
read -r mean worst count < mv.txt
echo "motion vectors vs matrices: mean $mean px, worst $worst px over $count pixels"
python3 -c "assert $count > 1000 and $mean < 0.05 and $worst < 0.5" || fail "motion vectors are off: mean $mean px, worst $worst px"
# Blender's names: the same frame as multilayer channels, the Vector pass (previous -> this,
# this -> next) from the same motion.
sed 's|  motion_vectors: true|  motion_vectors: true\n  aov_names: blender|; s|mv/p|mvb/p|' mv.yaml > mvb.yaml
run 0 render mvb.yaml -q --frames 1
run 0 info mvb/p.1.exr --json
json out.txt "ch=set(c.split()[0] for c in d['parts'][0]['channels']); assert {'ViewLayer.Combined.R','ViewLayer.Depth.Z','ViewLayer.Vector.X','ViewLayer.Vector.W'} <= ch and 'R' not in ch, ch"
oiiotool mvb/p.1.exr --ch ViewLayer.Vector.Z,ViewLayer.Vector.W,ViewLayer.Vector.X,ViewLayer.Vector.Y --chnames forward.u,forward.v,backward.u,backward.v -o vb.exr > /dev/null 2>&1
oiiotool mv/p.1.exr --ch backward.u,backward.v --mulc -1 -o neg.exr > /dev/null 2>&1
oiiotool mv/p.1.exr --ch forward.u,forward.v neg.exr --chappend -o vn.exr > /dev/null 2>&1
run 0 diff vb.exr vn.exr --fail 0 --failpercent 0 --hardfail 0
# Bad keys: exit 2 naming them.
sed 's/  motion_blur: {shutter_angle: 180.0}/  motion_blur: {shutter_angle: 180.0, shutter: 0.5}/' pan.yaml > bad.yaml
run 2 render bad.yaml -q
contains err.txt "not both"
sed 's/  depth_of_field: {f_stop: 0.5, sensor_width: 300.0}/  depth_of_field: {f_stop: 0.5, blades: 2}/' rack.yaml > bad.yaml
run 2 render bad.yaml -q
contains err.txt "blades"
sed '/depth_of_field/d' rack.yaml > bad.yaml
run 2 render bad.yaml -q
contains err.txt "focus needs depth_of_field"
