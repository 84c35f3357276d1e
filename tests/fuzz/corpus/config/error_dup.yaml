bake:
  sky: {generator: icosphere}
  sky: {generator: icosphere}
