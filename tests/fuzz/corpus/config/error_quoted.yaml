bake:
  sky:
    generator: icosphere
    level: "5"
