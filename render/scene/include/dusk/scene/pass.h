// What every render pass of a sample shares: the view, the light, the time, the wind, and the
// terrain's maps (grass stands on them, water reads the depth under it).
#pragma once

#include <glm/glm.hpp>

#include "dusk/gl/gl_api.h"
#include "dusk/gl/shader.h"
#include "dusk/sequence/animation.h"
#include "dusk/light/sun.h"

namespace dusk::scene {

struct PassView {
  glm::dmat4 view{1.0}, projection{1.0};  // this sample's (jittered) projection
  glm::dvec3 eye{0.0};            // of this view (a lens sample's eye is off the pinhole)
  glm::dvec3 placement_eye{0.0};  // the pinhole eye: what grass placement and the LOD follow
  glm::dvec3 forward{0.0, 0.0, -1.0};
  double seconds = 0;  // scene time of the sample
  light::Sun sun;
  sequence::WindState wind{};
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

// Sets sun_direction, sun_color, ambient and camera_position (where the program has them).
void setLightUniforms(const gl::GlApi& gl, const gl::Program& program, const light::Sun& sun, const glm::dvec3& eye);
// Sets heightmap (texture unit `unit`), map_size, texel_size and mesh_stride.
void setTerrainUniforms(const gl::GlApi& gl, const gl::Program& program, const TerrainMaps& maps, int heights_unit);

}  // namespace dusk::scene
