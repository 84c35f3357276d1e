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

// Where a frame's time went, summed over its samples (milliseconds): GL time of each pass from
// timestamp queries, the read-back, and the whole render() call on the CPU's clock. CPU-side
// work = total - sky - terrain - readback (LOD selection, uniforms, accumulation, the image).
struct FrameTiming {
  double sky_ms = 0, terrain_ms = 0, readback_ms = 0, total_ms = 0;
  double cpuMs() const { return total_ms - sky_ms - terrain_ms - readback_ms; }
};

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
  // The timing of the last render().
  const FrameTiming& timing() const { return timing_; }

 private:
  struct Gpu;
  GlContext& context_;
  const RenderSettings& settings_;
  std::unique_ptr<Gpu> gpu_;
  FrameTiming timing_;
};

// The gradient's u for a sun elevation, piecewise linear: 0 at 30° and above, 0.3 (the end of
// full day in the default gradient) at 10°, 0.5 (sunset) at the horizon, 0.7 (full night colours)
// at -10°, 1 at -18° (astronomical night) and below.
double gradientU(double elevation_deg);

}  // namespace dusk::render
