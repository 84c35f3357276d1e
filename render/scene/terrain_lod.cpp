// The chunked quadtree terrain LOD; see terrain_lod.h. F. Strugar, "Continuous Distance-Dependent
// Level of Detail for Rendering Heightmaps" (Journal of Graphics, GPU, and Game Tools 14, 2009), and
// the report's geomorphing terrain (chapter 2.1).
#include "dusk/scene/terrain_lod.h"

#include <algorithm>
#include <cmath>

namespace dusk::scene {

TerrainLod::TerrainLod(int width, int height, double texel_size, double min_height, double max_height, int stride, int grid,
                       double lod_distance)
    : width_(width), height_(height), stride_(std::max(1, stride)), grid_(std::max(4, grid & ~3)), levels_(1),
      texel_(texel_size), lo_(min_height), hi_(max_height), lod_distance_(lod_distance) {
  const int extent = std::max(width, height) - 1;
  while (grid_ * stride_ * (1 << (levels_ - 1)) < extent && levels_ < 16) ++levels_;
}

double TerrainLod::range(int level) const { return lod_distance_ * std::ldexp(1.0, level); }

bool TerrainLod::intersects(int x, int z, int size, double radius, const glm::dvec3& c) const {
  // The node's box in world space (texel (0, 0) at -(w - 1) / 2 · texel, as the heightmap convention).
  const double x0 = (x - 0.5 * (width_ - 1)) * texel_, x1 = (x + size - 0.5 * (width_ - 1)) * texel_;
  const double z0 = (z - 0.5 * (height_ - 1)) * texel_, z1 = (z + size - 0.5 * (height_ - 1)) * texel_;
  const double dx = std::max({x0 - c.x, 0.0, c.x - x1}), dy = std::max({lo_ - c.y, 0.0, c.y - hi_}), dz = std::max({z0 - c.z, 0.0, c.z - z1});
  return dx * dx + dy * dy + dz * dz <= radius * radius;
}

bool TerrainLod::selectNode(int x, int z, int level, const glm::dvec3& camera, std::vector<LodPatch>& out) const {
  if (x >= width_ - 1 || z >= height_ - 1) return true;  // entirely outside the heightmap: nothing to draw
  const int size = grid_ * stride_ * (1 << level);
  if (!intersects(x, z, size, range(level), camera)) return false;
  if (level == 0 || !intersects(x, z, size, range(level - 1), camera)) {
    out.push_back({x, z, level, grid_});
    return true;
  }
  const int half = size / 2;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const int cx = x + i * half, cz = z + j * half;
      if (!selectNode(cx, cz, level - 1, camera, out) && cx < width_ - 1 && cz < height_ - 1) out.push_back({cx, cz, level, grid_ / 2});
    }
  }
  return true;
}

std::vector<LodPatch> TerrainLod::select(const glm::dvec3& camera) const {
  std::vector<LodPatch> out;
  if (!selectNode(0, 0, levels_ - 1, camera, out)) out.push_back({0, 0, levels_ - 1, grid_});
  return out;
}

}  // namespace dusk::scene
