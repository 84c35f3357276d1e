# Golden case: the physical sky (the default) at noon on a clear day (equinox, latitude 35 degrees:
# the sun at 55 degrees), auto exposure, the camera looking north over the island and the sea.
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
  frames: 1
  time: {start: 12.0, end: 12.0}
  output: renders/noon.####.exr
  preview: renders/noon.####.png
  sun: {latitude: 35.0, declination: 0.0}
  terrain: {stride: 1}
  sky: {}
  water: {}
  camera:
    - {frame: 0, position: [0.0, 180.0, 1800.0], look_at: [0.0, 120.0, 0.0], fov: 60.0}
    - {frame: 1, position: [0.0, 180.0, 1800.0], look_at: [0.0, 120.0, 0.0], fov: 60.0}
