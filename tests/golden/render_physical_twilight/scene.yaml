# Golden case: the physical sky (the default) from sunset into nautical twilight, auto exposure:
# the sun at 6.1, 0, -6.1 and -12.2 degrees (equinox, latitude 35 degrees, half-hourly from 17:30),
# the camera looking west over the island toward the sun, except at -6.1 degrees, when it looks
# east into the Earth's shadow and the Belt of Venus.
seed: 21
bake:
  sky_dome: {generator: icosphere, level: 3}
  stars: {generator: star_field, size: 64, count: 100, equirect_width: 512, equirect_stars: 3000}
  island: {generator: island_heightmap, size: 128, texel_size: 16.0, erosion_iterations: 2}
  island_normals: {generator: normal_map, heightmap: island}
  materials: {generator: terrain_materials, size: 64}
  water: {generator: water_normals, size: 64, frames: 16}
atmosphere: {preset: clear}
render:
  resolution: [320, 180]
  frames: 4
  time: {start: 17.5, end: 19.0}
  output: renders/twilight.####.exr
  preview: renders/twilight.####.png
  sun: {latitude: 35.0, declination: 0.0}
  terrain: {stride: 1}
  sky: {}
  water: {}
  camera:
    - {frame: 0, position: [1500.0, 250.0, 0.0], look_at: [0.0, 200.0, 0.0], fov: 60.0}
    - {frame: 1, position: [1500.0, 250.0, 0.0], look_at: [0.0, 200.0, 0.0], fov: 60.0}
    - {frame: 2, position: [-1500.0, 250.0, 0.0], look_at: [0.0, 200.0, 0.0], fov: 60.0}
    - {frame: 3, position: [1500.0, 250.0, 0.0], look_at: [0.0, 200.0, 0.0], fov: 60.0}
