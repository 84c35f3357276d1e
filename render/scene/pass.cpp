#include "render/scene/pass.h"

#include <algorithm>

namespace dusk::render {

double FrameTiming::cpuMs() const {
  double passes_ms = 0;
  for (const auto& [name, t] : passes) passes_ms += t.wall_ms;
  return std::max(0.0, total_ms - passes_ms - readback_ms);
}

PassTiming& FrameTiming::pass(const std::string& name) {
  for (auto& [n, t] : passes) {
    if (n == name) return t;
  }
  return passes.emplace_back(name, PassTiming{}).second;
}

FrameTiming& FrameTiming::operator+=(const FrameTiming& o) {
  for (const auto& [name, t] : o.passes) {
    PassTiming& mine = pass(name);
    mine.gl_ms += t.gl_ms;
    mine.wall_ms += t.wall_ms;
  }
  readback_ms += o.readback_ms;
  total_ms += o.total_ms;
  return *this;
}


void setLightUniforms(const GlApi& gl, const Program& program, const Sun& sun, const glm::dvec3& eye) {
  const glm::vec3 sd(sun.direction), sc(sun.color), amb(sun.ambient), cam(eye);
  gl.ProgramUniform3f(program.id(), program.uniform("sun_direction"), sd.x, sd.y, sd.z);
  gl.ProgramUniform3f(program.id(), program.uniform("sun_color"), sc.x, sc.y, sc.z);
  gl.ProgramUniform3f(program.id(), program.uniform("ambient"), amb.x, amb.y, amb.z);
  gl.ProgramUniform3f(program.id(), program.uniform("camera_position"), cam.x, cam.y, cam.z);
}

void setTerrainUniforms(const GlApi& gl, const Program& program, const TerrainMaps& maps, int heights_unit) {
  gl.ProgramUniform1i(program.id(), program.uniform("heightmap"), heights_unit);
  gl.ProgramUniform2f(program.id(), program.uniform("map_size"), static_cast<float>(maps.width), static_cast<float>(maps.height));
  gl.ProgramUniform1f(program.id(), program.uniform("texel_size"), maps.texel_size);
  gl.ProgramUniform1f(program.id(), program.uniform("mesh_stride"), static_cast<float>(maps.stride));
}

}  // namespace dusk::render
