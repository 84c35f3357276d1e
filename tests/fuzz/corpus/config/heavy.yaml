# cli.interrupted: a heightmap and the Nubis cloud volumes (21 MiB of EXR, written for about a second).
seed: 5
bake:
  island: {generator: island_heightmap, size: 1024, texel_size: 4.0}
  clouds: {generator: cloud_volume}
