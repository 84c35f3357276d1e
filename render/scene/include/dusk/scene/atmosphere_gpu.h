// The atmosphere's per-frame tables made on the GPU from the baked ones (shaders/common/
// atmosphere.glsl, the GLSL twin of dusk/atmosphere/tables.h): the sky-view table of the sky pass
// (shaders/sky_view.comp, as atmosphere::computeSkyView) and the aerial perspective's volume
// (shaders/aerial.comp, as atmosphere::computeAerialPerspective). The CPU versions stay the
// reference (tests/unit/test_atmosphere_gpu.cpp holds the two together) and serve the bake's sky
// HDRIs and the exposure meter. On llvmpipe the GPU's tables cost about what the CPU's did (the
// sky-view 8 ms against 10.7, the aerial perspective 4.6 ms against 3.8, at 1280x720 on 2 cores);
// on a real GPU they are a few thousand short rays (not measured here), and the frame's light
// stays on the GPU.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "dusk/atmosphere/tables.h"
#include "dusk/gl/context.h"
#include "dusk/gl/object.h"
#include "dusk/gl/shader.h"

namespace dusk::scene {

class AtmosphereGpu {
 public:
  AtmosphereGpu(const gl::GlContext& context, std::shared_ptr<const atmosphere::Tables> tables,
                const std::optional<std::filesystem::path>& shader_dir);
  const atmosphere::Tables& tables() const { return *tables_; }

  // The sky-view table at radius r with the sun at zenith cosine mu_s into `light` and `mie`
  // (RGBA32F, cd/m2, width x 2 height; made when empty): sky.cpp's packing, computeSkyView's layout.
  void skyView(double r, double mu_s, int width, int height, int steps, bool ground_lit_by_sky, gl::Texture& light, gl::Texture& mie) const;

  // The aerial perspective from `camera` (world, the sea level at y = 0) along the columns'
  // `directions` (width x height, row-major) into `inscatter` (cd/m2) and `transmittance`
  // (RGBA32F 3D textures width x height x depth; made when empty).
  void aerialPerspective(const glm::dvec3& camera, const std::vector<glm::dvec3>& directions, int width, int height, const glm::dvec3& sun,
                         int depth, double reach, gl::Texture& inscatter, gl::Texture& transmittance) const;

 private:
  const gl::GlApi& gl_;
  std::shared_ptr<const atmosphere::Tables> tables_;
  void bindTables() const;
  gl::Texture transmittance_, scattering_, irradiance_;
  gl::Program sky_view_, aerial_;
  mutable gl::Texture directions_;
};

}  // namespace dusk::scene
