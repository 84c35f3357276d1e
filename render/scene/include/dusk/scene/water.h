// A calm ocean: the plane y = level out to the horizon, drawn as a full-screen pass that
// intersects each pixel's view ray with the plane (so it reaches the true horizon, with no far
// edge), writing the hit's depth.
//
// Surface: two layers of the baked animated tileable normals (water_normals: frames of a loop)
// scrolling across each other with the wind. Colour: Schlick's Fresnel (R0 = 0.02) between the
// water's body colour and a planar reflection (the sky and terrain mirrored about the plane,
// rendered first into an off-screen target `reflection` x the frame's size with a clip plane at
// the surface) sampled at the pixel, displaced by the normals; the sun's glint in the sun's colour.
// Depth under the surface (the terrain's heightmap) tints shallow water and fades the shoreline:
// the water's alpha rises from 0 at the waterline over `shore_fade` metres of depth.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "dusk/gl/context.h"
#include "dusk/gl/framebuffer.h"
#include "dusk/gl/fullscreen.h"
#include "dusk/gl/object.h"
#include "dusk/gl/shader.h"
#include "dusk/scene/pass.h"

namespace dusk::scene {

struct WaterSettings {
  std::string normals;        // water_normals asset; empty: no water
  double level = 0;           // metres: sea level
  double reflection = 0.5;    // reflection target size as a fraction of the frame's
  double scale = 80;          // metres per tile of the first normal layer (the second: 0.37 x)
  double period = 12;         // seconds per loop of the normals' animation
  double drift = 0.6;         // m/s: the layers' scrolling, along and across the wind
  double strength = 0.25;     // normal strength (1: as baked)
  double distortion = 0.04;   // the reflection's offset by the normals (fraction of the screen)
  glm::dvec3 deep_color{0.006, 0.03, 0.045}, shallow_color{0.04, 0.16, 0.14};
  double shallow_depth = 3;   // metres: the tint's depth scale
  double shore_fade = 1.5;    // metres of depth over which the shoreline fades in
  double glint = 80;          // the sun glint's intensity
};

// The view mirrored about the plane y = level (a reflection: its handedness flips).
glm::dmat4 mirroredView(const glm::dmat4& view, double level);

class WaterPass final : public Pass {
 public:
  // normals: the water_normals EXR (one part per frame: RGB signed normals, tangent space).
  WaterPass(const gl::GlContext& context, const WaterSettings& settings, const std::filesystem::path& normals, const TerrainMaps& maps,
            int width, int height, const std::optional<std::filesystem::path>& shader_dir);
  const char* name() const override { return "water"; }
  std::string reads() const override { return "water normals, the reflection, the terrain's heights, the target's depth; the sample's view, sun, wind and time"; }
  std::string writes() const override { return "the target's colour (blended) and depth"; }
  // The water over the target, depth-tested against the terrain there.
  void draw(const PassView& view, const gl::Framebuffer& target) override;
  // Where the reflection pass (reflection.h) renders the mirrored scene before draw().
  const gl::Framebuffer& reflection() const { return reflection_; }
  double level() const { return settings_.level; }

 private:
  const gl::GlApi& gl_;
  const WaterSettings& settings_;
  const TerrainMaps& maps_;
  gl::Program program_;
  gl::Framebuffer reflection_;
  gl::FullScreen full_screen_;
  gl::Texture normals_;
  int frames_ = 1;
};

}  // namespace dusk::scene
