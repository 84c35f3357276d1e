# Golden case: the post stack (glow, the report's post depth of field, ghosting) over three
# frames of a pan, rendered in order (ghosting reads the previous frame).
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
  frames: 3
  time: {start: 16.9, end: 16.95}
  output: renders/post.#.exr
  terrain: {stride: 1}
  sky: {model: gradient, clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  water: {}
  post: [{effect: glow, radius: 4.0, strength: 0.5}, {effect: depth_of_field, radius: 4.0, range: 2000.0}, {effect: ghosting, persistence: 0.5}]
  camera:
    - {frame: 0, position: [1500.0, 12.0, 150.0], look_at: [0.0, 25.0, 0.0], fov: 50.0}
    - {frame: 2, position: [1500.0, 12.0, 150.0], look_at: [0.0, 25.0, 200.0], fov: 50.0}
