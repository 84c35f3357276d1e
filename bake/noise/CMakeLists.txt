# dusk_noise: value, gradient and Worley noise, periodic in 2D/3D; fBm; seeded random numbers.
dusk_module(noise SOURCES noise.cpp)
