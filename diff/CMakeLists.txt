# dusk_diff: image comparison with thresholds (OpenImageIO idiff's rules) and NVIDIA's FLIP.
dusk_module(diff SOURCES compare.cpp flip.cpp PUBLIC dusk_foundation)
