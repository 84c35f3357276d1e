# Golden case: a shoreline (shallow tint, the sand fading under the water) and the calm sea
# reflecting the island and the low sun (glint), 4 samples.
seed: 31
bake:
  sky_dome: {generator: icosphere, level: 3}
  stars: {generator: star_field, size: 64, count: 100, equirect_width: 512, equirect_stars: 3000}
  sky: {generator: sky_gradient}
  island: {generator: island_heightmap, size: 256, texel_size: 8.0, height: 120.0, erosion_iterations: 4}
  island_normals: {generator: normal_map, heightmap: island}
  materials: {generator: terrain_materials, size: 64}
  clouds: {generator: cloud_volume, method: report, size: 32, cells: 4, layers: 2, atlas: false}
  grass: {generator: grass_blades, width: 256, height: 128, variants: 4}
  water: {generator: water_normals, size: 64, frames: 16}
render:
  resolution: [320, 180]
  samples: 4
  frames: 2
  time: {start: 14.0, end: 16.9}
  output: renders/water.#.exr
  sun: {latitude: 35.0, declination: 0.0}
  terrain: {stride: 1}
  sky: {model: gradient, clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  water: {}
  camera:
    - {frame: 0, position: [-840.0, 45.0, 40.0], look_at: [-745.0, 0.0, 0.0], fov: 55.0}
    - {frame: 1, position: [1500.0, 12.0, 150.0], look_at: [0.0, 25.0, 0.0], fov: 50.0}
