// The terrain quadtree LOD: patches tile the heightmap once, neighbours differ by at most one
// level, nearer is finer, and big heightmaps keep a bounded triangle count.
#include <gtest/gtest.h>

#include <map>

#include "dusk/scene/terrain_lod.h"

namespace dusk::scene {
namespace {

// Every level-0 quad cell of the map, counted once per patch that covers it.
std::map<std::pair<int, int>, int> coverage(const TerrainLod& lod, const std::vector<LodPatch>& patches, int width) {
  std::map<std::pair<int, int>, int> cells;
  const int s = lod.stride();
  for (const LodPatch& p : patches) {
    const int span = p.quads * (s << p.level);
    for (int z = p.z; z < p.z + span; z += s) {
      for (int x = p.x; x < p.x + span; x += s) {
        if (x < width - 1 && z < width - 1) ++cells[{x / s, z / s}];
      }
    }
  }
  return cells;
}

TEST(TerrainLod, PatchesTileTheMapExactlyOnce) {
  const int w = 1025;
  TerrainLod lod(w, w, 2.0, -20, 120, 2, 32, 150);
  for (glm::dvec3 cam : {glm::dvec3(0, 50, 0), glm::dvec3(-900, 30, 700), glm::dvec3(5000, 300, 0)}) {
    auto patches = lod.select(cam);
    auto cells = coverage(lod, patches, w);
    EXPECT_EQ(cells.size(), static_cast<size_t>(512 * 512)) << "camera " << cam.x;
    for (const auto& [cell, n] : cells) ASSERT_EQ(n, 1) << cell.first << "," << cell.second;
  }
}

TEST(TerrainLod, NearIsFinerAndNeighboursDifferByOneLevelAtMost) {
  const int w = 1025;
  TerrainLod lod(w, w, 2.0, -20, 120, 2, 32, 150);
  const glm::dvec3 cam(100, 40, -200);
  auto patches = lod.select(cam);
  // The level of each level-0 cell.
  std::map<std::pair<int, int>, int> level;
  for (const LodPatch& p : patches) {
    const int span = p.quads * (2 << p.level);
    for (int z = p.z; z < std::min(p.z + span, w - 1); z += 2) {
      for (int x = p.x; x < std::min(p.x + span, w - 1); x += 2) level[{x / 2, z / 2}] = p.level;
    }
  }
  for (const auto& [cell, l] : level) {
    for (auto [dx, dz] : {std::pair{1, 0}, std::pair{0, 1}}) {
      auto it = level.find({cell.first + dx, cell.second + dz});
      if (it != level.end()) {
        ASSERT_LE(std::abs(it->second - l), 1) << cell.first << "," << cell.second;
      }
    }
  }
  // The cell under the camera is at level 0, a far corner coarser.
  const int cx = static_cast<int>((cam.x / 2.0 + 512) / 2), cz = static_cast<int>((cam.z / 2.0 + 512) / 2);
  EXPECT_EQ(level.at({cx, cz}), 0);
  EXPECT_GE(level.at({0, 511}), 2);
}

TEST(TerrainLod, BigHeightmapsKeepABoundedTriangleCount) {
  size_t triangles[2] = {0, 0};
  int k = 0;
  for (int w : {4097, 8193}) {
    TerrainLod lod(w, w, 2.0, -20, 300, 1, 32, 100);
    size_t t = 0;
    for (const LodPatch& p : lod.select({0, 60, 0})) t += static_cast<size_t>(2 * p.quads * p.quads);
    triangles[k++] = t;
    EXPECT_LT(t, 400000u) << w;  // a full-resolution grid would be 2 (w - 1)² triangles: 33M and 134M
  }
  // Four times the area adds about one more ring of coarse patches, not four times the triangles.
  EXPECT_LT(static_cast<double>(triangles[1]), 1.5 * static_cast<double>(triangles[0]));
}

}  // namespace
}  // namespace dusk::scene
