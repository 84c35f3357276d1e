// The frame renderer: the sky dome (baked gradient, stars, sun, clouds on a plane moved by the
// wind model) and the terrain (baked heightmap
// as a grid, normal map, material layers) for one time of day and camera pose, into a float
// framebuffer read back as scene-linear RGBA plus Z (distance along the view axis, metres).
//
// With grass (dusk/scene/grass.h) and water (dusk/scene/water.h: a reflection pass first),
// exact motion blur and depth of field over the samples (render/sequence/samples.h), motion
// vectors, and the post stack (dusk/post/stack.h) after accumulation.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <utility>
#include <vector>
#include <memory>
#include <optional>
#include <string>

#include "dusk/image.h"
#include "dusk/gl/context.h"
#include "dusk/scene/pass.h"
#include "dusk/render/settings.h"

namespace dusk::render {

// The baked files the renderer reads, by asset name (each asset's files in output order).
using AssetFiles = std::map<std::string, std::vector<std::filesystem::path>>;

// One rendered frame as read back: scene-linear RGBA, the first sample's GL depth and, when the
// scene asks for previews and OpenColorIO's transform runs on the GPU, the display preview as
// RGBA8 (otherwise empty: the caller makes it with Preview::apply). The conversion to output
// images is left to the caller (dusk render's writer threads), off the render loop.
struct RenderedFrame {
  int width = 0, height = 0;
  std::vector<float> rgba, depth;  // row 0 at the top
  std::vector<float> motion;       // with motion vectors: forward u, v, backward u, v (pixels, y up)
  bool blender_names = false;      // aov_names: blender
  std::vector<uint8_t> display;
  std::map<std::string, ImageAttribute> attributes;
  std::map<std::string, std::array<float, 16>> matrices;
  // R, G, B, A (= 1), Z (distance along the view axis in metres; the sky 65504) and, with
  // motion vectors, forward.u, forward.v, backward.u, backward.v (Nuke's motion channels: pixels
  // to the next and the previous frame, y up), with the frame's attributes and matrices. With
  // Blender's names instead: ViewLayer.Combined.R/G/B/A, ViewLayer.Depth.Z and ViewLayer.Vector.X-W
  // (xy: the motion from the previous frame, zw: to the next), as its multilayer EXRs have them.
  Image scene() const;
  // The preview as 8-bit RGBA (values k / 255), if the renderer made one.
  std::optional<Image> preview() const;
};

class Renderer {
 public:
  Renderer(gl::GlContext& context, const RenderSettings& settings, const AssetFiles& assets,
           const std::optional<std::filesystem::path>& shader_dir = {});
  ~Renderer();
  // Frame i of the sequence: RGBA (A = 1) and Z, with the frame's metadata as attributes. With
  // `samples` > 1 the colour is the mean of that many renders with sub-pixel jitter (Halton 2, 3
  // offsets: anti-aliasing now, the sample loop motion blur and depth of field will use),
  // accumulated in an RGBA32F target; Z comes from the first, unjittered sample.
  // on_sample(k) is called before sample k (0-based) is rendered: progress reporting.
  RenderedFrame render(int frame, int samples = 1, const std::function<void(int)>& on_sample = {});
  // Whether render() makes the display previews (OpenColorIO's GPU shader).
  bool displaysOnGpu() const;
  // The timing of the last render().
  const gl::FrameTiming& timing() const { return timing_; }

 private:
  struct Gpu;
  gl::GlContext& context_;
  const RenderSettings& settings_;
  std::unique_ptr<Gpu> gpu_;
  gl::FrameTiming timing_;
};

// The gradient's u for a sun elevation, piecewise linear: 0 at 30° and above, 0.3 (the end of
// full day in the default gradient) at 10°, 0.5 (sunset) at the horizon, 0.7 (full night colours)
// at -10°, 1 at -18° (astronomical night) and below.
double gradientU(double elevation_deg);

}  // namespace dusk::render
