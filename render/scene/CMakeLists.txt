# dusk_scene: the render passes, one per file (terrain LOD, grass, water ...).
dusk_module(scene SOURCES grass.cpp pass.cpp terrain_lod.cpp water.cpp PUBLIC dusk_gl dusk_light PRIVATE dusk_noise)
