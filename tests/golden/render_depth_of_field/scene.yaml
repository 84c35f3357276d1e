# Golden case: thin-lens depth of field, a rack focus along the ground (8 m, then 80 m), 16 samples.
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
  resolution: [160, 90]
  samples: 16
  frames: 2
  time: {start: 11.0, end: 11.0}
  output: renders/focus.#.exr
  depth_of_field: {f_stop: 0.5, sensor_width: 300.0, blades: 6}
  terrain: {stride: 1, material_scale: 6.0}
  sky: {model: gradient}
  camera:
    - {frame: 0, position: [-300.0, 54.5, 0.0], look_at: [-260.0, 50.0, 0.0], fov: 40.0, focus: 8.0}
    - {frame: 1, position: [-300.0, 54.5, 0.0], look_at: [-260.0, 50.0, 0.0], fov: 40.0, focus: 80.0}
