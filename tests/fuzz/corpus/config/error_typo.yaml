bake:
  sky:
    generator: icosphere
    levle: 3
