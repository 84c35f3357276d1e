// The sky pass. See sky.h; the shading is shaders/sky.frag.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "dusk/scene/sky.h"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "dusk/atomic_file.h"
#include "dusk/error.h"
#include "dusk/gl/texture.h"
#include "dusk/io/draco_io.h"
#include "dusk/io/exr_io.h"

namespace dusk::scene {

double gradientU(double e) {
  if (e >= 30.0) return 0.0;
  if (e >= 10.0) return 0.3 * (30.0 - e) / 20.0;
  if (e >= -10.0) return 0.5 - 0.02 * e;
  if (e >= -18.0) return 0.7 + 0.3 * (-10.0 - e) / 8.0;
  return 1.0;
}

SkyPass::SkyPass(const gl::GlContext& context, const SkySettings& s, const SkyAssets& assets, const std::optional<std::filesystem::path>& shader_dir)
    : gl_(context.gl()), settings_(s), program_(context, "sky.vert", "sky.frag", shader_dir) {
  io::DecodedMesh dome = io::decodeDraco(readFile(assets.dome), "dome");
  dome_.upload(gl_, &dome.mesh.positions[0].x, dome.mesh.positions.size() * 3, 3, dome.mesh.indices);
  gradient_ = gl::texture2D(gl_, io::readExr(assets.gradient), {"R", "G", "B", "A"}, GL_RGBA16F, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
  stars_ = gl::texture2D(gl_, io::readExr(assets.stars), {"R", "G", "B"}, GL_RGBA32F, GL_REPEAT, GL_CLAMP_TO_EDGE);
  program_.set("gradient", unit::kGradient)
      .set("stars", unit::kStars)
      .set("sky_intensity", s.intensity)
      .set("star_exposure", s.star_exposure)
      .set("clouds", unit::kClouds)
      .set("cloud_amount", assets.clouds ? 1.0f : 0.0f);
  if (assets.clouds) {
    // The volume's first channel (report: Y density; nubis: R, Perlin-Worley) as a 3D texture.
    std::vector<io::ExrPart> slices = io::readExrParts(*assets.clouds);
    const int w = slices.at(0).image.width, h = slices.at(0).image.height, d = static_cast<int>(slices.size());
    std::vector<float> voxels;
    voxels.reserve(static_cast<size_t>(w) * h * d);
    for (const io::ExrPart& slice : slices) {
      const size_t nc = slice.image.channelCount();
      for (size_t p = 0; p < slice.image.pixelCount(); ++p) voxels.push_back(slice.image.pixels[p * nc]);
    }
    clouds_ = gl::createTexture(gl_, GL_TEXTURE_3D);
    const GLuint t = clouds_.id();
    gl_.TextureStorage3D(t, 1, GL_R16F, w, h, d);
    gl_.TextureSubImage3D(t, 0, 0, 0, 0, w, h, d, GL_RED, GL_FLOAT, voxels.data());
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) gl_.TextureParameteri(t, wrap, GL_REPEAT);
    gl_.TextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    program_.set("cloud_height", s.cloud_height).set("cloud_scale", s.cloud_scale).set("cloud_cover", s.cloud_cover).set("cloud_softness", s.cloud_softness);
  }
  context.check("sky set-up");
}

void SkyPass::draw(const PassView& view, const gl::Framebuffer& target) {
  target.bind();
  drawWith(view.view, view.projection, view);
}

void SkyPass::drawWith(const glm::dmat4& v, const glm::dmat4& p, const PassView& sample) const {
  gl_.DepthMask(GL_TRUE);  // the clear obeys the mask; full-screen passes leave it off
  gl_.ClearColor(0, 0, 0, 1);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_FALSE);
  gl_.UseProgram(program_.id());
  program_.set("rotation_projection", glm::mat4(p * glm::dmat4(glm::dmat3(v))));
  setLightUniforms(program_, sample.sun, sample.eye);
  program_.set("sun_u", gradientU(sample.sun.elevation_deg))
      .set("cloud_offset", glm::vec3(static_cast<float>(sample.wind.offset.x), static_cast<float>(sample.wind.offset.y),
                                     static_cast<float>(std::fmod(sample.seconds / settings_.cloud_period, 1.0))));
  gl_.BindTextureUnit(unit::kGradient, gradient_.id());
  gl_.BindTextureUnit(unit::kStars, stars_.id());
  if (clouds_) gl_.BindTextureUnit(unit::kClouds, clouds_.id());
  dome_.draw();
}

}  // namespace dusk::scene
