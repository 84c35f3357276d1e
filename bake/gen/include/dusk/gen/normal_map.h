// normal_map — tangent-space normals of a heightmap asset.
//
// Gradients in world units (heights in metres over the heightmap's texel size, times
// `height_scale`) by central differences, Sobel or Scharr (both normalized to the slope of a
// plane); n = normalize(-dh/dx, -dh/dy, 1) in tangent space with x = +u (east) and, for the
// OpenGL convention, y = up in the image (north, -v) — DirectX flips y. A plane gives (0, 0, 1)
// exactly; h = a·x gives (-a, 0, 1) / sqrt(1 + a²). Edges wrap (tileable input) or clamp.
// Stored as signed xyz in R, G, B (not remapped to 0..1), half (default) or float: never 8-bit.
// With `mips`, a multi-part EXR with one part per level ("mip_0" full size, each next level half
// the size by 2x2 averaging of the previous level's normals, renormalized), down to 1x1.
#pragma once

#include "dusk/gen/registry.h"
#include "dusk/gen/terrain.h"
#include "dusk/image.h"

namespace dusk::gen {

struct NormalMapParams {
  std::string method = "central";    // central | sobel | scharr
  std::string convention = "opengl"; // opengl (Y+) | directx (Y-)
  std::string edges = "clamp";       // clamp | wrap
  float height_scale = 1.0f;
  int jobs = 1;
};

Image normalMap(const Heightmap& h, const NormalMapParams& p);
// The next mip level: 2x2 averages of the normals (odd edges repeat), renormalized.
Image normalMip(const Image& level);

Generator normalMapGenerator();

}  // namespace dusk::gen
