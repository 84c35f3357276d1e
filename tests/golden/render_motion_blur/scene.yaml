# Golden case: exact motion blur, a fast camera pan over the sea with a 180° shutter, 16 samples.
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
  frames: 3
  time: {start: 12.0, end: 12.05}
  output: renders/blur.#.exr
  motion_blur: {shutter_angle: 180.0}
  motion_vectors: true
  terrain: {stride: 1}
  sky: {model: gradient, clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  water: {}
  camera:
    - {frame: 0, position: [-1200.0, 250.0, 1200.0], look_at: [0.0, 30.0, 0.0], fov: 50.0}
    - {frame: 2, position: [-1100.0, 250.0, 1300.0], look_at: [1500.0, 30.0, 1500.0], fov: 50.0}
