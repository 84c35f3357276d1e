# cli.interop: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# Every file dusk writes, read by the reference tools: draco_decoder for .drc, the Khronos glTF
# validator for .glb (plus a decode of its Draco payload), exrheader and OpenImageIO for .exr.
cat > interop.yaml <<'YAML'
seed: 5
bake:
  dome: {generator: icosphere, level: 3}
  dome_plain: {generator: icosphere, method: frequency, frequency: 5, glb: uncompressed}
  island: {generator: island_heightmap, size: 128, erosion_iterations: 2}
  normals: {generator: normal_map, heightmap: island, mips: true}
  terrain: {generator: terrain_mesh, heightmap: island, stride: 8}
  terrain_plain: {generator: terrain_mesh, heightmap: island, stride: 16, glb: uncompressed}
  stars: {generator: star_field, size: 64, count: 100, equirect_width: 128, equirect_stars: 500}
  clouds: {generator: cloud_volume, shape_size: 16, shape_cells: 2, detail_size: 8, detail_cells: 2, curl_size: 16}
  clouds_report: {generator: cloud_volume, method: report, size: 16, cells: 4, layers: 2}
  sky: {generator: sky_gradient, width: 32, height: 16}
  materials: {generator: terrain_materials, size: 64}
  grass: {generator: grass_blades, width: 128, height: 64}
  water: {generator: water_normals, size: 16, frames: 4}
YAML
run 0 bake interop.yaml --export out
command -v draco_decoder >/dev/null || fail "draco_decoder (package draco) is needed"
command -v exrheader >/dev/null || fail "exrheader (package openexr) is needed"
for drc in out/*.drc; do
  draco_decoder -i "$drc" -o "$drc.ply" > decode.log 2>&1 || { cat decode.log; fail "draco_decoder cannot decode $drc"; }
  "$DUSK" info "$drc" --json > info.json
  py ply_matches_info "$drc.ply" || fail "draco_decoder and dusk disagree on $drc"
done
for exr in out/*.exr; do
  exrheader "$exr" > /dev/null 2>&1 || fail "exrheader cannot read $exr"
  idiff -a "$exr" "$exr" > idiff.log 2>&1 || { cat idiff.log; fail "OpenImageIO cannot read every part of $exr"; }
done
# glTF: every .glb through the Khronos validator, and each Draco payload through draco_decoder.
for glb in out/*.glb; do
  py glb_draco_matches_accessors "$glb" || fail "the Draco payload of $glb does not match its accessors"
done
npm_dir="${DUSK_TEST_NPM:-$HOME/.cache/dusk-test/npm}"
if [[ ! -d "$npm_dir/node_modules/gltf-validator" ]]; then
  if ! command -v npm >/dev/null || ! npm install --silent --no-audit --no-fund --prefix "$npm_dir" gltf-validator@2.0.0-dev.3.10 > npm.log 2>&1; then
    echo "SKIP: the Khronos glTF validator (npm gltf-validator) cannot be installed here: $(tail -1 npm.log 2>/dev/null || echo 'no npm')"
    exit 77
  fi
fi
node validate.js "$npm_dir/node_modules/gltf-validator" out/*.glb > validator.txt 2>&1 || { cat validator.txt; fail "the glTF validator found errors"; }
cat validator.txt
