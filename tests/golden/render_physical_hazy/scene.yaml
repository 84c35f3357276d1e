# Golden case: the hazy preset (20 km visibility) in the afternoon (equinox, latitude 35
# degrees, 15:30: the sun at 30 degrees in the south-west), auto exposure, the camera looking
# west across the island toward the sun.
seed: 21
bake:
  sky_dome: {generator: icosphere, level: 3}
  stars: {generator: star_field, size: 64, count: 100, equirect_width: 512, equirect_stars: 3000}
  island: {generator: island_heightmap, size: 128, texel_size: 16.0, erosion_iterations: 2}
  island_normals: {generator: normal_map, heightmap: island}
  materials: {generator: terrain_materials, size: 64}
  water: {generator: water_normals, size: 64, frames: 16}
atmosphere: {preset: hazy}
render:
  resolution: [320, 180]
  frames: 1
  time: {start: 15.5, end: 15.5}
  output: renders/hazy.####.exr
  preview: renders/hazy.####.png
  sun: {latitude: 35.0, declination: 0.0}
  terrain: {stride: 1}
  sky: {}
  water: {}
  camera:
    - {frame: 0, position: [1700.0, 150.0, -300.0], look_at: [0.0, 100.0, 0.0], fov: 60.0}
    - {frame: 1, position: [1700.0, 150.0, -300.0], look_at: [0.0, 100.0, 0.0], fov: 60.0}
