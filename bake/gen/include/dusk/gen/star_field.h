// star_field — night-sky star textures, two of them:
//
//  1. dome.exr: the report's star image (chapter 4.2, figure 4.2b): a black square of `size`²
//     texels with `count` randomly placed pixels in shades of white, inside a centred circle of
//     radius `radius` · size / 2. The sky dome samples it with its x and z coordinates (Y up) and
//     blends it under the sky gradient's night alpha. Channels R, G, B = shade (display-referred
//     0..1, linear), A = shade; half float.
//  2. equirect.exr (when `equirect_width` > 0): a full-sphere star map, equirectangular, width
//     `equirect_width`, height width / 2, stored as scene-linear luminance in cd/m² (R = G = B) so
//     a renderer can expose it physically. `equirect_stars` stars are placed uniformly on the
//     sphere, magnitudes drawn from m_min..m_limit with the number of stars brighter than m
//     growing as 10^(0.47 m) (close to the observed naked-eye counts: ~9000 stars to magnitude
//     6.5), illuminance E = 2.54e-6 lux · 10^(-0.4 m) (Vega's, for m = 0), spread over one texel:
//     L = E / Ω_texel with Ω_texel = (2π / W)(π / H) sin θ. Mapping as the icosphere's UVs:
//     u = 0.5 + atan2(-z, x) / 2π, v = acos(y) / π (row 0 is the zenith, +Y up, right-handed).
// Deterministic: positions and shades come from SplitMix64 seeded with the asset seed.
// Source: the report in shared/seed, 4.2 (sky dome, stars); magnitude counts after Seares (1925),
// Vega's illuminance from Allen, "Astrophysical Quantities".
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include "dusk/gen/registry.h"
#include "dusk/image.h"

namespace dusk::gen {

struct StarFieldParams {
  uint64_t seed = 1;
  int size = 1024;
  int count = 4000;
  double radius = 1.0;
  double shade_min = 0.25;
  double shade_max = 1.0;
  int equirect_width = 2048;
  int equirect_stars = 9000;
  double magnitude_min = -1.5;
  double magnitude_limit = 6.5;
};

Image starDome(const StarFieldParams& p);
Image starEquirect(const StarFieldParams& p);

Generator starFieldGenerator();

}  // namespace dusk::gen
