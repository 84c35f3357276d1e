// The terrain pass (report chapter 2): the baked heightmap as an R32F texture drawn through the
// chunked quadtree LOD (terrain_lod.h), geomorphed along y in the vertex shader by each vertex's
// own distance band, lit with the baked normal map and the material layers (sand, grass, rock,
// snow) blended by height with rock on steep slopes, detail bump mapping, and the sun's ambient,
// diffuse and Phong (or Blinn-Phong) light. Depth-tested into the target.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dusk/gl/context.h"
#include "dusk/gl/mesh.h"
#include "dusk/gl/object.h"
#include "dusk/gl/shader.h"
#include "dusk/scene/pass.h"
#include "dusk/scene/terrain_lod.h"

namespace dusk::scene {

struct TerrainSettings {
  std::string heightmap = "island", normal_map = "island_normals", materials = "materials";  // assets
  int stride = 2;              // heightmap texels per quad at the finest LOD level
  int grid = 32;               // quads per LOD patch side
  double lod_distance = 300;   // metres: range of the finest level (each level doubles it)
  double material_scale = 24;  // metres per material tile
  bool blinn = false;  // specular: blinn (half vector) instead of phong (reflection vector)
};

// The baked files the terrain reads: the heightmap, the normal map and the material layers.
struct TerrainAssets {
  std::filesystem::path heightmap, normal_map, materials;
};

class TerrainPass final : public Pass {
 public:
  TerrainPass(const gl::GlContext& context, const TerrainSettings& settings, const TerrainAssets& assets,
              const std::optional<std::filesystem::path>& shader_dir);
  const char* name() const override { return "terrain"; }
  std::string reads() const override { return "heightmap, normal map, material layers; the sample's view and sun"; }
  std::string writes() const override { return "the target's colour and depth"; }
  void draw(const PassView& view, const gl::Framebuffer& target) override;
  // The LOD patches for sample.placement_eye through `view_projection` into the bound target,
  // kept where dot((world, 1), clip) >= 0 (the reflection clips at the water).
  void drawWith(const glm::mat4& view_projection, const glm::vec4& clip, const PassView& sample);

  const TerrainMaps& maps() const { return maps_; }
  // The height band of the grass layer: from halfway into its blend to where snow begins (metres).
  double grassBottom() const { return grass_start_ + 0.5 * grass_blend_; }
  double snowStart() const { return snow_start_; }
  // What the last draw drew.
  size_t patches() const { return patches_.size(); }
  size_t triangles() const { return triangles_; }

 private:
  const gl::GlApi& gl_;
  gl::Program program_;
  gl::Texture heights_, normals_, albedo_, detail_;
  gl::GpuMesh full_, quadrant_;
  std::unique_ptr<TerrainLod> lod_;
  TerrainMaps maps_;
  float grass_start_ = 1.5f, grass_blend_ = 4.0f, snow_start_ = 0;
  std::optional<glm::dvec3> selected_for_;  // the eye the patches were selected for
  std::vector<LodPatch> patches_;
  size_t triangles_ = 0;
};

}  // namespace dusk::scene
