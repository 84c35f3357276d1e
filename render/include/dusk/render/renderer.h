// The frame renderer: a frame of the sequence as an ordered list of passes (dusk/scene/pass.h)
// assembled from the settings: reflection (with water), sky, terrain, grass, water, motion
// vectors; run for each of the frame's samples (exact motion blur and depth of field,
// dusk/sequence/samples.h), accumulated in a float target, then the post stack
// (dusk/post/stack.h) and the display preview; read back as scene-linear RGBA plus Z (distance
// along the view axis, metres).
#pragma once

#include <filesystem>
#include <glm/vec2.hpp>
#include <functional>
#include <map>
#include <utility>
#include <vector>
#include <memory>
#include <optional>
#include <string>

#include "dusk/atmosphere/tables.h"
#include "dusk/gl/context.h"
#include "dusk/image.h"
#include "dusk/io/heightmap.h"
#include "dusk/render/settings.h"
#include "dusk/scene/pass.h"
#include "dusk/sequence/samples.h"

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
  float exposure_scale = 1.0f;  // the previews' (the display is already exposed)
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
  // `samples` > 1 the colour is the mean of that many samples (dusk/sequence/samples.h: times over
  // the shutter, points on the lens, Halton (2, 3) pixel jitter), accumulated in an RGBA32F
  // target; Z (and the motion vectors) come from sample 0, the pinhole at the frame's time.
  // on_sample(k) is called before sample k (0-based) is rendered: progress reporting.
  RenderedFrame render(int frame, int samples = 1, const std::function<void(int)>& on_sample = {});
  // Whether render() makes the display previews (OpenColorIO's GPU shader).
  bool displaysOnGpu() const;
  // The timing of the last render().
  const gl::FrameTiming& timing() const { return timing_; }
  // The sample's passes in order: name, and what each reads and writes.
  std::vector<std::pair<std::string, std::string>> passes() const;

 private:
  struct Gpu;
  // What sample `sample` (at `fs` of the frame's schedule) of frame `frame` sees.
  scene::PassView sampleView(int frame, int sample, const sequence::FrameSample& fs) const;
  // Runs the passes for one sample, accumulates it; the pinhole sample's depth into `depth`.
  void renderSample(const scene::PassView& view, int samples, std::vector<float>& depth);
  std::map<std::string, ImageAttribute> frameAttributes(int frame, int samples) const;
  gl::GlContext& context_;
  const RenderSettings& settings_;
  std::unique_ptr<Gpu> gpu_;
  std::shared_ptr<const atmosphere::Tables> atmosphere_;  // sky.model: physical
  // The previews' EV100 of a frame (exposure.h; nullopt for stops), and auto's reading at an instant.
  std::optional<double> frameEv100(int frame) const;
  // The frame's aerial perspective volume, computed for its first sample and bound for all.
  void prepareAerialPerspective(const scene::PassView& view);
  double meteredEv100(double t) const;
  mutable std::map<double, double> meter_readings_;
  io::Heightmap meter_terrain_;  // exposure: auto: the terrain the meter's rays meet, and its lowest and highest
  glm::dvec2 meter_terrain_range_{0.0};
  gl::FrameTiming timing_;
};

}  // namespace dusk::render
