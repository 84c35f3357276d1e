#include "dusk/scene/pass.h"

namespace dusk::scene {

void setLightUniforms(const gl::Program& program, const light::Sun& sun, const glm::dvec3& eye) {
  program.set("sun_direction", glm::vec3(sun.direction))
      .set("sun_color", glm::vec3(sun.color))
      .set("ambient", glm::vec3(sun.ambient))
      .set("camera_position", glm::vec3(eye));
}

void setTerrainUniforms(const gl::Program& program, const TerrainMaps& maps) {
  program.set("heightmap", unit::kHeightmap)
      .set("map_size", glm::vec2(static_cast<float>(maps.width), static_cast<float>(maps.height)))
      .set("texel_size", maps.texel_size)
      .set("mesh_stride", static_cast<float>(maps.stride));
}

}  // namespace dusk::scene
