# Golden case: the island at noon, at sunset and at midnight (equinox, latitude 35°), small, with
# the report's cloud volume on the cloud plane.
seed: 21
bake:
  sky_dome: {generator: icosphere, level: 3}
  stars: {generator: star_field, size: 64, count: 100, equirect_width: 512, equirect_stars: 3000}
  sky: {generator: sky_gradient}
  island: {generator: island_heightmap, size: 128, texel_size: 16.0, erosion_iterations: 2}
  island_normals: {generator: normal_map, heightmap: island}
  materials: {generator: terrain_materials, size: 64}
  clouds: {generator: cloud_volume, method: report, size: 32, cells: 4, layers: 2, atlas: false}
render:
  resolution: [320, 180]
  frames: 3
  time: {start: 12.0, end: 24.0}    # noon, 18:00 (sunset at the equinox), midnight
  output: renders/times.####.exr
  preview: previews/times.####.png
  sun: {latitude: 35.0, declination: 0.0}
  terrain: {stride: 1}
  sky: {model: gradient, star_exposure: 300.0, clouds: clouds, cloud_height: 1200.0, cloud_scale: 3000.0, cloud_cover: 0.6}
  camera:
    - {frame: 0, position: [-1500.0, 300.0, 1300.0], look_at: [0.0, 30.0, 0.0], fov: 55.0}
    - {frame: 2, position: [-1400.0, 320.0, 1400.0], look_at: [0.0, 30.0, 0.0], fov: 55.0}
