# dusk_scene: the render passes, one per file (sky, terrain with its LOD, reflection, grass, water,
# motion vectors), and what they share (pass.h).
dusk_module(scene
  SOURCES atmosphere_gpu.cpp grass.cpp motion.cpp pass.cpp reflection.cpp sky.cpp terrain.cpp terrain_lod.cpp water.cpp
  PUBLIC dusk_gl dusk_light
  PRIVATE dusk_io dusk_noise)
