# cli.determinism: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
# Same recipe, same bytes: --jobs 1 and --jobs 2 bake identical files.
cat > det.yaml <<'YAML'
seed: 9
bake:
  island: {generator: island_heightmap, size: 128, erosion_iterations: 4}
  normals: {generator: normal_map, heightmap: island}
  terrain: {generator: terrain_mesh, heightmap: island, stride: 8}
  clouds: {generator: cloud_volume, shape_size: 32, shape_cells: 2, detail_size: 16, curl_size: 32}
  report: {generator: cloud_volume, method: report, size: 32, cells: 8, layers: 3}
  stars: {generator: star_field, size: 128, equirect_width: 256}
  materials: {generator: terrain_materials, size: 64}
  grass: {generator: grass_blades, width: 128, height: 64}
  water: {generator: water_normals, size: 32, frames: 8}
  sky: {generator: sky_gradient}
  dome: {generator: icosphere, level: 4}
YAML
"$DUSK" --cache c1 bake det.yaml --jobs 1 --export e1 -q || fail "bake with --jobs 1 failed"
"$DUSK" --cache c2 bake det.yaml --jobs 2 --export e2 -q || fail "bake with --jobs 2 failed"
(cd e1 && sha256sum $(ls | grep -v index.json)) > h1.txt
(cd e2 && sha256sum $(ls | grep -v index.json)) > h2.txt
diff h1.txt h2.txt || fail "--jobs changed the bytes of an asset"
[[ $(wc -l < h1.txt) -ge 15 ]] || fail "expected every asset's files"
sed 's/seed: 9/seed: 10/' det.yaml > det2.yaml
"$DUSK" --cache c3 bake det2.yaml --export e3 -q || fail "bake with another seed failed"
(cd e3 && sha256sum star_field_128.dome.exr island_heightmap_128.exr) > h3.txt
! grep -qFf h3.txt h1.txt || fail "another seed gave the same bytes"
