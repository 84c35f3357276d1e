bake:
  sky: {generator: "ÿ"}
