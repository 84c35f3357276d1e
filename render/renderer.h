// The frame renderer: the sky dome (baked gradient, stars, sun, clouds on a plane moved by the
// wind model) and the terrain (baked heightmap
// as a grid, normal map, material layers) for one time of day and camera pose, into a float
// framebuffer read back as scene-linear RGBA plus Z (distance along the view axis, metres).
//
// Not yet: grass, water, camera effects.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "bake/core/image.h"
#include "render/gl/context.h"
#include "render/scene/render_scene.h"

namespace dusk::render {

// The baked files the renderer reads, by asset name (each asset's files in output order).
using AssetFiles = std::map<std::string, std::vector<std::filesystem::path>>;

class Renderer {
 public:
  Renderer(GlContext& context, const RenderSettings& settings, const AssetFiles& assets,
           const std::optional<std::filesystem::path>& shader_dir = {});
  ~Renderer();
  // Frame i of the sequence: RGBA (A = 1) and Z, with the frame's metadata as attributes. With
  // `samples` > 1 the colour is the mean of that many renders with sub-pixel jitter (Halton 2, 3
  // offsets: anti-aliasing now, the sample loop motion blur and depth of field will use); Z comes
  // from the first, unjittered sample.
  Image render(int frame, int samples = 1);

 private:
  struct Gpu;
  GlContext& context_;
  const RenderSettings& settings_;
  std::unique_ptr<Gpu> gpu_;
};

// The gradient's u for a sun elevation, piecewise linear: 0 at 30° and above, 0.3 (the end of
// full day in the default gradient) at 10°, 0.5 (sunset) at the horizon, 0.7 (full night colours)
// at -10°, 1 at -18° (astronomical night) and below.
double gradientU(double elevation_deg);

}  // namespace dusk::render
