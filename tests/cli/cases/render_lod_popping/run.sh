# cli.render_lod_popping: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# Terrain LOD: no popping in a slow camera dolly.
# A slow camera dolly (1.5 m a frame, 700 m from the terrain, 40 frames): between consecutive
# frames, each terrain pixel of the later one is reprojected into the earlier one through the
# frames' worldToCamera/worldToNDC and Z (tests/tools/reproject.cpp), so the camera's own motion
# cancels and what remains is the terrain changing under it. No pair may exceed its neighbours'
# median by more than 0.1 m; the same dolly with the geomorph taken out must (the control).
[[ -x ${DUSK_TEST_REPROJECT:-} ]] || fail "DUSK_TEST_REPROJECT is not set to tests/tools' dusk_test_reproject"
dolly() {  # dolly DIR [--shader-dir D]
  local dir=$1; shift
  { cat "$TESTS/fixtures/lod_base.yaml"; cat <<YAML
render:
  resolution: [240, 160]
  frames: 40
  time: {start: 12.0, end: 12.0}
  output: $dir/f.##.exr
  terrain: {stride: 1, grid: 8, lod_distance: 40.0}
  sky: {model: gradient}
  camera:
    - {frame: 0, position: [0.0, 220.0, 700.0], look_at: [0.0, 0.0, 0.0], fov: 60.0}
    - {frame: 39, position: [0.0, 200.0, 640.0], look_at: [0.0, 0.0, -60.0], fov: 60.0}
YAML
  } > dolly.yaml
  "$DUSK" render dolly.yaml -q "$@" || fail "dolly render $dir failed"
  for i in $(seq 0 38); do
    "$DUSK_TEST_REPROJECT" $dir/f.$(printf %02d $i).exr $dir/f.$(printf %02d $((i + 1))).exr || fail "reprojection $dir $i failed"
  done > $dir.txt
  [[ $(wc -l < $dir.txt) == 39 ]] || fail "residuals missing for $dir"
  python3 -c "import sys; assert all(int(l.split()[1]) > 10000 for l in open('$dir.txt')), 'too few terrain pixels'" || fail "the dolly sees too little terrain"
}
dolly morph
read -r jump at < <(py jumps morph.txt)
echo "geomorphed: largest jump $jump m at frame $at"
python3 -c "assert $jump < 0.1" || fail "the terrain pops: frame $at changes $jump m more than its neighbours"
cp -r "$SRC/shaders" nomorph
sed -i 's/  w.y = k > 0.0 ? mix(fine, meshHeight(t, 2.0 \* s), k) : fine;/  w.y = h;/' nomorph/terrain.vert
grep -q '  w.y = h;' nomorph/terrain.vert || fail "could not take the geomorph out of shaders/terrain.vert (the test needs updating)"
dolly plain --shader-dir nomorph
read -r jump at < <(py jumps plain.txt)
echo "without geomorphing: largest jump $jump m at frame $at"
python3 -c "assert $jump > 0.2" || fail "the test does not see the pops of a terrain without geomorphing ($jump m)"
