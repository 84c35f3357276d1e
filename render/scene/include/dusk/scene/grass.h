// Waving grass (report chapter 3, after Fernando's GPU Gems ch. 7): star-shaped objects of N
// textured quads (N = 1: single randomly turned quads) in a square of side `box` metres around the
// camera, drawn with one instanced draw call.
//
// Placement: the objects are made once at base positions p in [0, box)² and moved to the camera
// in whole steps of `box` (the report's wrap): n = ceil((c - p) / box - 0.5) per axis, position
// p + box n, where c is the box centre: the eye pushed forward by box / 2 along the horizontal
// view direction (the box's back edge stays behind the camera). The field is therefore the same
// periodic pattern everywhere, fixed in the world: deterministic, and identical when the camera
// comes back. Heights and normals come from the terrain's heightmap and normal map in the vertex
// shader, so grass and terrain are lit alike; objects whose centre is outside the height band,
// on a slope steeper than max_slope or off the map collapse (are not drawn). Near the box border
// objects shrink away, each from its own random distance within the fade band, so the grass thins
// and lowers into the terrain and the border never shows as an edge (the back border, through or
// near the eye and out of view, fades less the more the view follows its axis).
//
// Waving: the top vertices move along the wind direction (the clouds' wind model) by
// sway · (0.35 + 0.65 cos(2π f t + φ)), φ from the object's centre (the report's "local chaos"),
// plus gusts: bands across the field travelling downwind at gust_speed.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <cstdint>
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

namespace dusk::scene {

struct GrassSettings {
  std::string texture;  // grass_blades asset; empty: no grass
  int quads = 3;        // quads per star object
  double box = 100;     // metres: side of the square of grass around the camera
  double density = 5;   // objects per square metre
  double width = 0.9, height = 0.6;  // metres, of one quad
  double height_variation = 0.35;    // ± fraction of the height
  double color_variation = 0.2;      // ± fraction of the brightness
  double alpha_threshold = 0.6;      // fragments below are discarded
  std::optional<double> min_height, max_height;  // metres; default: the terrain's grass layer
  double max_slope = 35;   // degrees
  double fade = 0.5;       // fraction of the half box over which the border thins out
  double sway = 0.08;      // metres at the top of a quad
  double frequency = 0.7;  // Hz
  double gust = 0.1;       // metres of extra sway in a gust
  double gust_speed = 5;   // m/s, downwind
  double gust_length = 30; // metres between gust fronts
  int count() const { return static_cast<int>(density * box * box); }
};

// The box centre for an eye looking along `forward`: eye.xz + box / 2 · forward.xz / |forward.xz|
// (the eye itself when looking straight down or up).
glm::dvec2 grassBoxCenter(const glm::dvec3& eye, const glm::dvec3& forward, double box);
// The report's wrap: base + box · ceil((center - base) / box - 0.5), in (center - box/2, center + box/2].
glm::dvec2 grassWrap(const glm::dvec2& base, const glm::dvec2& center, double box);

struct GrassObject {
  glm::vec2 base;        // metres in [0, box)²
  float angle;           // radians: the star's turn
  float border_fade;     // [0, 1): drawn where the border distance exceeds it x the fade band
  float variant;         // texture variant index
  float height_scale;    // 1 ± height_variation
  float tint;            // 1 ± color_variation
};

// `count` objects from the seed (SplitMix64; the same on every machine).
std::vector<GrassObject> grassObjects(uint64_t seed, int count, double box, int variants, double height_variation, double color_variation);

class GrassPass final : public Pass {
 public:
  // blades: the grass_blades EXR (premultiplied RGBA, variants side by side, tips at the top);
  // objects collapse outside min_height..max_height unless the settings give the band.
  GrassPass(const gl::GlContext& context, const GrassSettings& settings, uint64_t seed, const std::filesystem::path& blades,
            const TerrainMaps& maps, double default_min_height, double default_max_height, const std::optional<std::filesystem::path>& shader_dir);
  const char* name() const override { return "grass"; }
  std::string reads() const override { return "grass blades, the terrain's heights and normals; the sample's view, sun, wind and time"; }
  std::string writes() const override { return "the target's colour and depth"; }
  void draw(const PassView& view, const gl::Framebuffer& target) override;
  int objects() const { return count_; }

 private:
  const gl::GlApi& gl_;
  const GrassSettings& settings_;
  const TerrainMaps& maps_;
  gl::Program program_;
  gl::GpuMesh star_;
  gl::Texture blades_;
  int count_ = 0;
};

}  // namespace dusk::scene
