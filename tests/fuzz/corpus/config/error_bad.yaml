seed: 1
bake:
  sky:
    generator: icosphere
    level: eight
