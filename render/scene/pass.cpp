#include "dusk/scene/pass.h"

namespace dusk::scene {

void setLightUniforms(const gl::GlApi& gl, const gl::Program& program, const light::Sun& sun, const glm::dvec3& eye) {
  const glm::vec3 sd(sun.direction), sc(sun.color), amb(sun.ambient), cam(eye);
  gl.ProgramUniform3f(program.id(), program.uniform("sun_direction"), sd.x, sd.y, sd.z);
  gl.ProgramUniform3f(program.id(), program.uniform("sun_color"), sc.x, sc.y, sc.z);
  gl.ProgramUniform3f(program.id(), program.uniform("ambient"), amb.x, amb.y, amb.z);
  gl.ProgramUniform3f(program.id(), program.uniform("camera_position"), cam.x, cam.y, cam.z);
}

void setTerrainUniforms(const gl::GlApi& gl, const gl::Program& program, const TerrainMaps& maps, int heights_unit) {
  gl.ProgramUniform1i(program.id(), program.uniform("heightmap"), heights_unit);
  gl.ProgramUniform2f(program.id(), program.uniform("map_size"), static_cast<float>(maps.width), static_cast<float>(maps.height));
  gl.ProgramUniform1f(program.id(), program.uniform("texel_size"), maps.texel_size);
  gl.ProgramUniform1f(program.id(), program.uniform("mesh_stride"), static_cast<float>(maps.stride));
}

}  // namespace dusk::scene
