# dusk default scene: a procedural island at dusk.
#
# This file is compiled into the `dusk` binary and used when no scene is given, so `dusk bake`
# works from any directory. Every key is documented in docs/config.md; `dusk schema --markdown`
# prints the generator parameter reference from the code itself.

# Scene seed (integer 0..4294967295, default 1). Every seeded generator uses it unless an asset
# sets its own `seed`. Same seed + same dusk version = byte-identical assets.
seed: 1

# Assets to bake into the cache. Each key is an asset name ([a-z][a-z0-9_]*); `generator`
# defaults to the asset name; the other keys are that generator's parameters (all optional).
bake:
  # Geodesic sphere used as the sky dome: 10·4^5 + 2 = 10242 shared vertices, 20480 triangles.
  sky_dome:
    generator: icosphere
    method: recursive     # recursive | frequency
    level: 5              # 0..8 subdivisions (method recursive)
    glb: draco            # draco | uncompressed

  # Night sky: the report's star dome image (1024², 4000 stars in a circle) and a 2048x1024
  # equirectangular star map in cd/m² (9000 stars, magnitudes -1.5..6.5), seeded by `seed`.
  stars:
    generator: star_field
    size: 1024            # texels
    count: 4000
    equirect_width: 2048  # texels; 0 disables the star map

  # Cloud noise: Nubis-style 128³ RGBA shape volume, 32³ detail volume and 128² curl map, each
  # volume also as a flipbook atlas. method: report gives the report's layered value-noise cube.
  clouds:
    generator: cloud_volume
    method: nubis         # nubis | report
    shape_size: 128       # texels
    shape_cells: 4        # base Worley/Perlin cells (must divide shape_size)
    detail_size: 32       # texels
    curl_size: 128        # texels

  # The island: 1024² heights in metres (2 m texels: a 2 km island), Perlin fBm with a radial
  # falloff to the sea and 20 passes of thermal erosion.
  island:
    generator: island_heightmap
    size: 1024            # texels
    texel_size: 2.0       # m
    height: 120.0         # m above sea level at most
    erosion_iterations: 20

  # Tangent-space normals of the island (OpenGL convention, half floats, with mips).
  island_normals:
    generator: normal_map
    heightmap: island
    mips: true

  # The island as a mesh for other engines (every 4th sample: 256² vertices).
  terrain:
    generator: terrain_mesh
    heightmap: island
    stride: 4

  # The sky dome's colour gradient: time of day along x (day, sunset at 0.5, night), zenith to
  # horizon along y, alpha 0 at night so the stars show through. Colours are linear Rec.709.
  sky:
    generator: sky_gradient
    width: 256            # texels (time of day)
    height: 128           # texels (zenith to horizon)
    sunset: 0.5
    night_alpha: 0.0

  # Terrain material layers (sand, grass, rock, snow): 512² tileable albedo and normals each.
  materials:
    generator: terrain_materials
    size: 512             # texels

  # Grass blade texture: 4 tuft variants side by side, 12 blades each, 512x256.
  grass:
    generator: grass_blades
    width: 512
    height: 256
    variants: 4

  # Calm water: 128² normals, 32 frames of a seamless loop.
  water:
    generator: water_normals
    size: 128
    frames: 32

  # Your own terrain instead of the procedural island (not baked by default: it needs a file).
  # PNG 8/16-bit, TIFF or EXR; 8/16-bit values are 0..1 before height_scale; relative paths
  # start at this file's folder. Point normal_map and terrain_mesh at it with `heightmap: mine`.
  #   mine:
  #     generator: heightmap_file
  #     file: terrain/height.png
  #     channel: R            # default: the only channel, else Y, else R
  #     height_scale: 150.0   # m per unit
  #     texel_size: 2.0       # m

# The time-lapse `dusk render` makes of the island: dawn to night in 48 frames.
render:
  resolution: [960, 540]        # pixels
  frames: 48
  time: {start: 5.0, end: 21.5} # local solar hours of the first and last frame
  output: renders/island.####.exr   # scene-linear EXR, half, RGBA + Z
  preview: renders/island.####.png  # sRGB previews through OpenColorIO
  view: ACES 1.0 - SDR Video    # or Un-tone-mapped
  exposure: 0.0                 # stops, previews only
  sun: {latitude: 35.0, declination: 12.0, intensity: 3.0, ambient: 0.35}
  terrain: {heightmap: island, normal_map: island_normals, materials: materials, stride: 2, grid: 32,
            lod_distance: 300.0, material_scale: 24.0}
  # Waving grass around the camera (density: objects per m², the grass pass's cost) and the calm
  # sea with its planar reflection (reflection: the reflection target's size, a fraction of the frame).
  grass: {texture: grass, density: 5.0, box: 100.0, quads: 3}
  water: {normals: water, level: 0.0, reflection: 0.5}
  sky: {model: gradient, dome: sky_dome, gradient: sky, stars: stars, intensity: 1.0, star_exposure: 300.0,
        clouds: clouds, cloud_height: 1500.0, cloud_scale: 6000.0, cloud_cover: 0.62,
        wind: {speed: 0.00002, period: 1800.0, spread: 25.0, direction: 30.0}}
  camera:                       # keyframes by frame number; Catmull-Rom between them
    - {frame: 0, position: [-1500.0, 140.0, 1200.0], look_at: [0.0, 20.0, 0.0], fov: 50.0}
    - {frame: 24, position: [-200.0, 220.0, 1600.0], look_at: [0.0, 30.0, 0.0], fov: 48.0}
    - {frame: 47, position: [1300.0, 160.0, 1300.0], look_at: [0.0, 20.0, 0.0], fov: 46.0}
