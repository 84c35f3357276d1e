# cli.render_lod: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# Terrain LOD: no cracks between patches of different levels (seen from above, through several
# LOD transitions, every pixel is terrain: no sky shows through).
{ cat "$TESTS/fixtures/lod_base.yaml"; cat <<'YAML'
render:
  resolution: [240, 160]
  frames: 1
  time: {start: 12.0, end: 12.0}
  output: top/top.####.exr
  terrain: {stride: 1, grid: 8, lod_distance: 25.0}
  sky: {model: gradient}
  camera:
    - {frame: 0, position: [0.0, 380.0, 0.0], look_at: [0.0, 0.0, 1.0], fov: 60.0}
    - {frame: 1, position: [0.0, 380.0, 0.0], look_at: [0.0, 0.0, 1.0], fov: 60.0}
YAML
} > top.yaml
run 0 render top.yaml
oiiotool top/top.0000.exr --ch Z --printstats > stats.txt 2>&1 || fail "oiiotool cannot read the frame"
py no_cracks  || fail "the sky shows through the terrain seen from above (a crack)"
run 0 info top/top.0000.exr --json
json out.txt "a=d['parts'][0]['attributes']; assert int(a['dusk:terrain_patches']) > 20, a"
