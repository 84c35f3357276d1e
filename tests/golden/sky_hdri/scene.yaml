# Golden case: a sky HDRI for other engines (sky_environment) with the sun 10 degrees up in the
# south-west (azimuth 225), the default clear atmosphere, 256x128 float, with the sun's disc.
bake:
  hdri: {generator: sky_environment, sun_elevations: [10], sun_azimuth: 225, width: 256, sun_disc: true}
