# Golden case: grass close-up at noon and backlit grass at sunset (the camera looking into the low
# sun), 4 samples: the grass pass over the terrain, waving in the wind.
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
  time: {start: 12.0, end: 17.6}    # noon; the sun low in the west
  output: renders/grass.#.exr
  sun: {latitude: 35.0, declination: 0.0}
  terrain: {stride: 1}
  sky: {model: gradient, clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  grass: {}
  water: {}
  camera:
    - {frame: 0, position: [-300.0, 53.2, 0.0], look_at: [-280.0, 50.5, 6.0], fov: 55.0}
    - {frame: 1, position: [-300.0, 53.2, 0.0], look_at: [-330.0, 52.5, -4.0], fov: 55.0}
