// Chunked quadtree LOD for the terrain (continuous distance-based LOD, after Strugar's CDLOD,
// 2009), geomorphed along y in the vertex shader as the report's terrain does (chapter 2.1).
//
// In heightmap texels: level 0 quads are `stride` texels wide, level L quads stride · 2^L; every
// patch is a grid of `grid` x `grid` quads. A node at level L covers grid · stride · 2^L texels.
// Selection: a node is refined while its box (the whole terrain's height range) intersects the
// sphere of radius range(L - 1) around the camera; range(L) = lod_distance · 2^L metres. Where a
// node is refined only in part, the children that stay coarse are drawn as quadrants of the
// parent's grid. The vertex shader (shaders/terrain.vert) geomorphs every vertex by its own
// distance d: in the band of level m (range(m - 1) < d <= range(m); m from the patch's level up
// to one above it) the height blends from the level-m mesh's to the level-(m + 1) mesh's between
// 0.7 · range(m) and range(m). A vertex's height is thus the same in a patch and in its
// children, so a split or merge does not pop, and on a patch border the finer side is fully
// morphed to its coarser neighbour's mesh (no cracks).
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace dusk::scene {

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
  std::vector<LodPatch> select(const glm::dvec3& camera) const;

 private:
  bool selectNode(int x, int z, int level, const glm::dvec3& camera, std::vector<LodPatch>& out) const;
  bool intersects(int x, int z, int size_texels, double radius, const glm::dvec3& camera) const;
  int width_, height_, stride_, grid_, levels_;
  double texel_, lo_, hi_, lod_distance_;
};

}  // namespace dusk::scene
