#include "dusk/scene/water.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "dusk/gl/texture.h"

namespace dusk::scene {

glm::dmat4 mirroredView(const glm::dmat4& view, double level) {
  // World mirror about y = level: y -> 2 level - y.
  glm::dmat4 mirror(1.0);
  mirror[1][1] = -1.0;
  mirror[3][1] = 2.0 * level;
  return view * mirror;
}

WaterPass::WaterPass(const gl::GlContext& context, const WaterSettings& s, const std::vector<const Image*>& normal_frames, const TerrainMaps& maps,
                     int width, int height, const std::optional<std::filesystem::path>& shader_dir)
    : gl_(context.gl()), settings_(s), maps_(maps), program_(context, "fullscreen.vert", "water.frag", shader_dir) {
  const int rw = std::max(16, static_cast<int>(std::lround(width * s.reflection)));
  const int rh = std::max(16, static_cast<int>(std::lround(height * s.reflection)));
  reflection_ = std::make_unique<gl::Framebuffer>(context, rw, rh, GL_RGBA16F, true);
  normals_ = gl::textureArray(gl_, normal_frames, {"R", "G", "B"}, GL_RGBA16F);
  frames_ = static_cast<int>(normal_frames.size());
  gl_.CreateVertexArrays(1, &vao_);
  const GLuint p = program_.id();
  setTerrainUniforms(gl_, program_, maps, 6);
  gl_.ProgramUniform1i(p, program_.uniform("water_normals"), 8);
  gl_.ProgramUniform1i(p, program_.uniform("reflection"), 9);
  gl_.ProgramUniform1f(p, program_.uniform("frames"), static_cast<float>(frames_));
  gl_.ProgramUniform1f(p, program_.uniform("level"), static_cast<float>(s.level));
  gl_.ProgramUniform1f(p, program_.uniform("tile"), static_cast<float>(s.scale));
  gl_.ProgramUniform1f(p, program_.uniform("strength"), static_cast<float>(s.strength));
  gl_.ProgramUniform1f(p, program_.uniform("distortion"), static_cast<float>(s.distortion));
  gl_.ProgramUniform3f(p, program_.uniform("deep_color"), static_cast<float>(s.deep_color.x), static_cast<float>(s.deep_color.y),
                       static_cast<float>(s.deep_color.z));
  gl_.ProgramUniform3f(p, program_.uniform("shallow_color"), static_cast<float>(s.shallow_color.x), static_cast<float>(s.shallow_color.y),
                       static_cast<float>(s.shallow_color.z));
  gl_.ProgramUniform2f(p, program_.uniform("depth_scales"), static_cast<float>(s.shallow_depth), static_cast<float>(s.shore_fade));
  gl_.ProgramUniform1f(p, program_.uniform("glint"), static_cast<float>(s.glint));
  gl_.ProgramUniform2f(p, program_.uniform("viewport"), static_cast<float>(width), static_cast<float>(height));
  context.check("water set-up");
}

WaterPass::~WaterPass() {
  gl_.DeleteTextures(1, &normals_);
  gl_.DeleteVertexArrays(1, &vao_);
}

void WaterPass::draw(const PassView& view) {
  const GLuint p = program_.id();
  gl_.UseProgram(p);
  const glm::mat4 vp = view.viewProjection(), inverse_vp = glm::inverse(glm::mat4(view.projection * view.view));
  gl_.ProgramUniformMatrix4fv(p, program_.uniform("view_projection"), 1, GL_FALSE, glm::value_ptr(vp));
  gl_.ProgramUniformMatrix4fv(p, program_.uniform("inverse_view_projection"), 1, GL_FALSE, glm::value_ptr(inverse_vp));
  setLightUniforms(gl_, program_, view.sun, view.eye);
  // The animation's place in its loop, and each layer's scroll (metres, wrapped to its tile so
  // that the floats stay small): along the wind, and across it at half speed for the second.
  const double cycle = view.seconds / settings_.period;
  gl_.ProgramUniform1f(p, program_.uniform("cycle"), static_cast<float>(cycle - std::floor(cycle)));
  const glm::dvec2 w = view.wind.direction, across(-w.y, w.x);
  const glm::dvec2 a = w * settings_.drift * view.seconds, b = (0.5 * across - 0.3 * w) * settings_.drift * view.seconds;
  const double t1 = settings_.scale, t2 = settings_.scale * 0.37;
  gl_.ProgramUniform4f(p, program_.uniform("scroll"), static_cast<float>(std::fmod(a.x, t1)), static_cast<float>(std::fmod(a.y, t1)),
                       static_cast<float>(std::fmod(b.x, t2)), static_cast<float>(std::fmod(b.y, t2)));
  gl_.BindTextureUnit(6, maps_.heights);
  gl_.BindTextureUnit(8, normals_);
  gl_.BindTextureUnit(9, reflection_->colorTexture());
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_TRUE);
  gl_.DepthFunc(GL_LESS);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.BindVertexArray(vao_);
  gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  gl_.Disable(GL_BLEND);
}

}  // namespace dusk::scene
