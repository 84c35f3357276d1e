// The render passes of a sample and what they share: the view, the light, the time, the wind,
// the terrain's maps (grass stands on them, water reads the depth under it), the texture units.
//
// A frame is an ordered list of passes that the renderer assembles from the settings
// (render/renderer.cpp): reflection (with water), sky, terrain, grass, water, motion. Each pass
// is one file in this folder with its shaders; it says what it reads and writes and is timed by
// its name. A new pass (atmosphere, clouds, shadows, moon) is a new file and one line there.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "dusk/gl/framebuffer.h"
#include "dusk/gl/gl_api.h"
#include "dusk/gl/shader.h"
#include "dusk/light/sun.h"
#include "dusk/sequence/animation.h"

namespace dusk::scene {

// Texture units, one per sampler role: a program's sampler of a role is set to its unit once; the
// texture is bound there before each draw. Full-screen passes read their input at kImage.
namespace unit {
inline constexpr int kImage = 0;         // a full-screen pass's input (accumulate, display, motion's depth)
inline constexpr int kNormalMap = 0;     // the terrain's normal map
inline constexpr int kAlbedo = 1;        // the material layers' albedo (array)
inline constexpr int kDetail = 2;        // their detail normals (array)
inline constexpr int kGradient = 3;      // the sky gradient
inline constexpr int kStars = 4;         // the star map
inline constexpr int kClouds = 5;        // the cloud volume
inline constexpr int kHeightmap = 6;     // the terrain's heights
inline constexpr int kBlades = 7;        // the grass blades
inline constexpr int kWaterNormals = 8;  // the water normals' frames (array)
inline constexpr int kReflection = 9;    // the water's reflection
inline constexpr int kSkyLight = 10;  // the physical sky's sky-view table: the light with Rayleigh's phase,
inline constexpr int kSkyMie = 11;    // and Mie's without (render/scene/sky.cpp)
inline constexpr int kAerialInscatter = 14;      // the frame's aerial perspective (common/aerial.glsl)
inline constexpr int kAerialTransmittance = 15;
inline constexpr int kAtmosphereTransmittance = 12;  // the baked tables, read by the compute programs
inline constexpr int kAtmosphereScattering = 13;     // that make the frame's (scene/atmosphere_gpu.h)
inline constexpr int kAtmosphereIrradiance = 16;
inline constexpr int kAtmosphereDirections = 17;
}  // namespace unit

// What a pass draws for one sample of a frame.
struct PassView {
  glm::dmat4 view{1.0}, projection{1.0};  // this sample's (jittered) projection
  glm::dvec3 eye{0.0};            // of this view (a lens sample's eye is off the pinhole)
  glm::dvec3 placement_eye{0.0};  // the pinhole eye: what grass placement and the LOD follow
  glm::dvec3 forward{0.0, 0.0, -1.0};
  double frame = 0;    // the frame this sample belongs to
  int sample = 0;      // which of the frame's samples (0: the pinhole at the frame's time)
  double seconds = 0;  // scene time of the sample
  light::Sun sun;
  sequence::WindState wind{};
  // Aerial perspective (sky.model: physical): the volume's depth in metres (0: none) and the
  // frame's size; its textures are bound at unit::kAerial*.
  float aerial_distance = 0.0f;
  glm::vec2 aerial_frame{1.0f};
  glm::mat4 viewProjection() const { return glm::mat4(projection * view); }
};

// The terrain's heightmap (R32F, metres) and normal map on the GPU, and where they lie: texel
// (i, j) is at world x = (i - (width - 1) / 2) texel_size, z = (j - (height - 1) / 2) texel_size.
struct TerrainMaps {
  GLuint heights = 0, normals = 0;
  int width = 0, height = 0;
  float texel_size = 1;
  float lowest = 0, highest = 0;  // metres
  int stride = 1;                 // texels per quad of the finest LOD level
};

// A render pass: one step of a sample.
class Pass {
 public:
  virtual ~Pass() = default;
  // Its name: its timing in `dusk render --json` (per_frame_ms.passes.<name>).
  virtual const char* name() const = 0;
  // What it reads and writes, in words (`dusk render -v` lists the frame's passes).
  virtual std::string reads() const = 0;
  virtual std::string writes() const = 0;
  // Whether it draws for sample k of a frame (default: every sample).
  virtual bool drawsSample(int sample) const { return sample >= 0; }
  // Draws the sample. `target` is the frame's HDR target (colour and depth); a pass that draws
  // elsewhere (the reflection, the motion vectors) binds its own.
  virtual void draw(const PassView& view, const gl::Framebuffer& target) = 0;
};

// Sets the aerial perspective's uniforms (common/aerial.glsl).
void setAerialUniforms(const gl::Program& program, const PassView& view);
// Sets sun_direction, sun_color, ambient and camera_position (where the program has them).
void setLightUniforms(const gl::Program& program, const light::Sun& sun, const glm::dvec3& eye);
// Sets heightmap (at unit::kHeightmap), map_size, texel_size and mesh_stride.
void setTerrainUniforms(const gl::Program& program, const TerrainMaps& maps);

}  // namespace dusk::scene
