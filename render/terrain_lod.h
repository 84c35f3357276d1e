// Chunked quadtree LOD for the terrain (continuous distance-based LOD, after Strugar's CDLOD,
// 2009), geomorphed along y in the vertex shader as the report's terrain does (chapter 2.1).
//
// In heightmap texels: level 0 quads are `stride` texels wide, level L quads stride · 2^L; every
// patch is a grid of `grid` x `grid` quads. A node at level L covers grid · stride · 2^L texels.
// Selection: a node is refined while its box (the whole terrain's height range) intersects the
// sphere of radius range(L - 1) around the camera; range(L) = lod_distance · 2^L metres. Where a
// node is refined only in part, the children that stay coarse are drawn as quadrants of the
// parent's grid. Vertices at level L morph toward level L + 1 between 0.7 · range(L) and
// range(L): their height blends to the coarser mesh's height at that point, so no vertex pops
// and a patch meets its coarser neighbour exactly (no cracks).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace dusk::render {

struct LodPatch {
  int x = 0, z = 0;  // origin in heightmap texels
  int level = 0;
  int quads = 0;     // grid or grid / 2 (a quadrant at its parent's level)
};

class TerrainLod {
 public:
  // The heightmap's size in texels, its texel size in metres, its height range in metres.
  TerrainLod(int width, int height, double texel_size, double min_height, double max_height, int stride, int grid, double lod_distance);
  int levels() const { return levels_; }
  int grid() const { return grid_; }
  int stride() const { return stride_; }
  double range(int level) const;
  // The morph start and end distance of a level (metres).
  double morphStart(int level) const { return 0.7 * range(level); }
  double morphEnd(int level) const { return range(level); }
  std::vector<LodPatch> select(const glm::dvec3& camera) const;

 private:
  bool selectNode(int x, int z, int level, const glm::dvec3& camera, std::vector<LodPatch>& out) const;
  bool intersects(int x, int z, int size_texels, double radius, const glm::dvec3& camera) const;
  int width_, height_, stride_, grid_, levels_;
  double texel_, lo_, hi_, lod_distance_;
};

}  // namespace dusk::render
