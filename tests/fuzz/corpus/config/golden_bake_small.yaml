# Golden case: small versions of every image generator, so that any change to their output
# shows up as a failing comparison (update on purpose with scripts/update-goldens.sh bake_small).
seed: 11
bake:
  island: {generator: island_heightmap, size: 64, erosion_iterations: 3}
  normals: {generator: normal_map, heightmap: island, mips: true}
  clouds: {generator: cloud_volume, shape_size: 16, shape_cells: 2, detail_size: 8, detail_cells: 2, curl_size: 16, atlas: false}
  clouds_report: {generator: cloud_volume, method: report, size: 16, cells: 4, layers: 2}
  sky: {generator: sky_gradient, width: 32, height: 16}
  materials: {generator: terrain_materials, size: 64}
  grass: {generator: grass_blades, width: 64, height: 32, variants: 2, blades: 4}
  water: {generator: water_normals, size: 16, frames: 4}
