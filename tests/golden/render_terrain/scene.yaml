# Golden case: terrain close-up and LOD dolly. Frame 0 looks across a slope of the island from
# 40 m above it in the afternoon sun (material layers by height, rock on the steep parts, detail
# bump mapping); frames 1-3 dolly forward over the island (the LOD levels move with the camera).
seed: 8
bake:
  sky_dome: {generator: icosphere, level: 3}
  stars: {generator: star_field, size: 16, count: 10, equirect_width: 64, equirect_stars: 100}
  sky: {generator: sky_gradient}
  island: {generator: island_heightmap, size: 256, texel_size: 4.0, height: 320.0, erosion_iterations: 4}
  island_normals: {generator: normal_map, heightmap: island}
  materials: {generator: terrain_materials, size: 64}
render:
  resolution: [320, 180]
  frames: 4
  time: {start: 15.5, end: 16.0}
  output: renders/terrain.####.exr
  sun: {latitude: 40.0, declination: 10.0}
  terrain: {stride: 1, grid: 16, lod_distance: 60.0, material_scale: 12.0}
  sky: {model: gradient}
  camera:
    - {frame: 0, position: [-380.0, 150.0, 300.0], look_at: [0.0, 120.0, 0.0], fov: 50.0}
    - {frame: 3, position: [-80.0, 260.0, 60.0], look_at: [300.0, 60.0, -240.0], fov: 50.0}
