bake:
  sky:
    generator: icosphere
    level:
    glb: draco
