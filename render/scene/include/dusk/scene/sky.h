// The sky pass (report chapter 4): the baked geodesic dome, coloured by the baked sky gradient
// for the sun's elevation (its sunset colours toward the sun's azimuth), the star map at night,
// the sun's disc and glow, and clouds from a baked cloud volume on a plane `cloud_height` metres
// up, one volume tile per `cloud_scale` metres, z = time (one volume depth per `cloud_period`
// seconds), moved by the report's Brownian wind. It clears the target and draws at the far
// plane, without depth.
//
// With sky.model: physical the dome shows the atmosphere instead (shaders/sky_physical.frag): the
// sky-view table (dusk/atmosphere/sky_view.h) made on the GPU once per frame (atmosphere_gpu.h), for the frame's
// first sample's sun at the camera's altitude, then per pixel the phase functions, the sun's disc
// and the stars and airglow through the air; the planar clouds over it, lit by the physical sun and sky.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "dusk/atmosphere/tables.h"
#include "dusk/gl/context.h"
#include "dusk/gl/mesh.h"
#include "dusk/gl/object.h"
#include "dusk/gl/shader.h"
#include "dusk/scene/atmosphere_gpu.h"
#include "dusk/scene/pass.h"
#include "dusk/sequence/animation.h"

namespace dusk::scene {

struct SkySettings {
  // gradient: the report's baked gradient; physical: the atmosphere's tables (sky_view.h).
  enum class Model { kGradient, kPhysical } model = Model::kPhysical;
  std::string dome = "sky_dome", gradient, stars = "stars";  // assets (gradient: the gradient model's)
  std::string atmosphere;  // the physical model's atmosphere asset (readRenderSettings: "atmosphere")
  double airglow = 21.6;  // the physical model's night sky, mag/arcsec2 (V)
  double intensity = 1.0;
  double star_exposure = 300;
  std::string clouds;  // cloud_volume asset; empty: no clouds
  double cloud_height = 1500, cloud_scale = 6000, cloud_cover = 0.45, cloud_softness = 0.25, cloud_period = 3600;
  sequence::WindParams wind;  // the clouds' drift, the grass's waving and the water's scrolling
};

// The baked files the sky reads: the dome's .drc, the gradient's EXR, the star field's
// equirectangular map and, with clouds, the cloud volume's first file.
struct SkyAssets {
  std::filesystem::path dome, gradient, stars;
  std::optional<std::filesystem::path> clouds;
  const AtmosphereGpu* atmosphere = nullptr;  // the physical model's (outlives the pass)
};

// The gradient's u for a sun elevation, piecewise linear: 0 at 30° and above, 0.3 (the end of
// full day in the default gradient) at 10°, 0.5 (sunset) at the horizon, 0.7 (full night colours)
// at -10°, 1 at -18° (astronomical night) and below.
double gradientU(double elevation_deg);

class SkyPass final : public Pass {
 public:
  SkyPass(const gl::GlContext& context, const SkySettings& settings, const SkyAssets& assets,
          const std::optional<std::filesystem::path>& shader_dir);
  ~SkyPass() override;
  const char* name() const override { return "sky"; }
  std::string reads() const override { return "dome, sky gradient, star map, cloud volume; the sample's sun, wind and time"; }
  std::string writes() const override { return "the target's colour (cleared first; depth cleared)"; }
  void draw(const PassView& view, const gl::Framebuffer& target) override;
  // The sky seen through `view` and `projection` (the reflection's mirrored view) into the bound
  // target, which it clears.
  void drawWith(const glm::dmat4& view, const glm::dmat4& projection, const PassView& sample) const;

 private:
  struct Physical;
  void drawPhysical(const PassView& sample) const;
  void setCloudSettings(const gl::Program& program) const;

  const gl::GlApi& gl_;
  const SkySettings& settings_;
  gl::Program program_;
  gl::GpuMesh dome_;
  gl::Texture gradient_, stars_, clouds_;
  std::unique_ptr<Physical> physical_;
};

}  // namespace dusk::scene
