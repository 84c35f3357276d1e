bake:
  sky: {generator: icosphere, level: 1}
render:
  frames: 0
