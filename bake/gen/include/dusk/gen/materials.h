// Surface textures made from noise: terrain material layers, grass blades, water normals.
//
// terrain_materials: sand, grass, rock and snow, each a tileable `size`² albedo (linear
//   Rec.709, 0..1) and tangent-space normal map (OpenGL convention, signed xyz) from one
//   tileable height field per layer (sand: fine value-noise fBm with wind ripples; grass: Perlin
//   fBm; rock: Worley F2 - F1 cracks over Perlin fBm; snow: soft value-noise fBm). One multi-part
//   EXR, a part per layer (named after it) with channels albedo.R/G/B and normal.X/Y/Z and the
//   attributes dusk:layer, dusk:specular_intensity, dusk:shininess (the report's per-layer
//   spec[i] = (intensity, shininess), chapter 2.3) and dusk:color_space. Albedo = colour ·
//   (1 + variation · (h - 0.5)), clamped to 0..1.
// grass_blades: `variants` columns of grass tufts on transparency (the report's chapter 3, quads
//   drawn with a blade texture): each column holds `blades` tapered, curved blades from the
//   bottom edge, coloured from base_color to tip_color with a per-blade shade; anti-aliased
//   coverage in A (the renderer discards below a threshold, e.g. 0.5); RGB premultiplied by A, as
//   OpenEXR defines RGBA. RGBA half.
// water_normals: animated tileable water normals: a Perlin fBm height field periodic in x, y
//   and time (z), `frames` time slices as a multi-part EXR ("frame_000", ...), signed xyz
//   normals (OpenGL convention) from central differences with wrap; frame `frames` would equal
//   frame 0, so the animation loops.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dusk/gen/registry.h"
#include "dusk/image.h"

namespace dusk::gen {

struct MaterialLayer {
  std::string name;
  std::array<float, 3> color;
  float variation = 0.3f;
  float bump = 1.0f;  // normal strength: height field units per texel
  float specular = 0.1f;
  float shininess = 8.0f;
};

// One layer's albedo (R, G, B) and normals (X, Y, Z) as a 6-channel image.
Image materialLayer(const MaterialLayer& layer, int size, uint64_t seed, int jobs);

struct GrassParams {
  uint64_t seed = 1;
  int width = 512;
  int height = 256;
  int variants = 4;
  int blades = 12;
  std::array<float, 3> base_color{0.035f, 0.09f, 0.015f};  // about the terrain grass layer's albedo, darker at the root
  std::array<float, 3> tip_color{0.15f, 0.30f, 0.06f};
};
Image grassBlades(const GrassParams& p);

struct WaterParams {
  uint64_t seed = 1;
  int size = 128;
  int frames = 32;
  int cells = 4;
  int time_cells = 2;
  int octaves = 3;
  float strength = 0.25f;
  int jobs = 1;
};
// Frame t of the animation (0 <= t < frames), normals R, G, B.
std::vector<Image> waterNormals(const WaterParams& p);

Generator terrainMaterialsGenerator();
Generator grassBladesGenerator();
Generator waterNormalsGenerator();

}  // namespace dusk::gen
