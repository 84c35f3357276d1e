// The atmosphere's per-frame tables on the GPU. See atmosphere_gpu.h.
#include "dusk/scene/atmosphere_gpu.h"

#include <algorithm>
#include <cmath>

#include "dusk/scene/pass.h"

namespace dusk::scene {
namespace {

// A table's texels as RGBA, or their logarithms (the tables sampled in the logarithm).
std::vector<float> rgbaOf(const atmosphere::Table& t, bool logs) {
  std::vector<float> out;
  out.reserve(t.texels.size() * 4);
  for (size_t i = 0; i < t.texels.size(); ++i) {
    const glm::vec3 v = logs ? glm::vec3(t.log_texels.at(i)) : t.texels[i];
    out.insert(out.end(), {v.x, v.y, v.z, 1.0f});
  }
  return out;
}

// An RGBA32F texture, bilinear, clamped (2D, or 3D with depth > 1).
gl::Texture storage(const gl::GlApi& gl, GLenum target, int width, int height, int depth) {
  gl::Texture t = gl::createTexture(gl, target);
  if (target == GL_TEXTURE_3D) {
    gl.TextureStorage3D(t.id(), 1, GL_RGBA32F, width, height, depth);
    gl.TextureParameteri(t.id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  } else {
    gl.TextureStorage2D(t.id(), 1, GL_RGBA32F, width, height);
  }
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T}) gl.TextureParameteri(t.id(), wrap, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return t;
}

gl::Texture tableTexture(const gl::GlApi& gl, int width, int height, const std::vector<float>& rgba) {
  gl::Texture t = storage(gl, GL_TEXTURE_2D, width, height, 1);
  gl.TextureSubImage2D(t.id(), 0, 0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
  return t;
}

void setParameters(const gl::Program& program, const atmosphere::Tables& tables) {
  const atmosphere::Parameters& p = tables.parameters;
  program.set("atm_bottom", p.bottom_radius)
      .set("atm_top", p.top_radius)
      .set("atm_rayleigh", glm::vec3(p.rayleigh_scattering))
      .set("atm_rayleigh_height", p.rayleigh_scale_height)
      .set("atm_mie_scattering", p.mie_scattering)
      .set("atm_mie_extinction", p.mie_extinction)
      .set("atm_mie_height", p.mie_scale_height)
      .set("atm_mie_g", p.mie_g)
      .set("atm_ozone", glm::vec3(p.ozone_absorption))
      .set("atm_ozone_layer", glm::vec3(glm::dvec3(p.ozone_bottom, p.ozone_peak, p.ozone_top)))
      .set("atm_ground_albedo", p.ground_albedo)
      .set("atm_sun_radius", p.sun_angular_radius)
      .set("atm_mie_legendre", glm::vec2(glm::dvec2(tables.multiple_scattering.mie_chi1, tables.multiple_scattering.mie_chi2)))
      .set("atm_transmittance", unit::kAtmosphereTransmittance)
      .set("atm_scattering", unit::kAtmosphereScattering)
      .set("atm_irradiance", unit::kAtmosphereIrradiance);
}

}  // namespace

AtmosphereGpu::AtmosphereGpu(const gl::GlContext& context, std::shared_ptr<const atmosphere::Tables> tables,
                             const std::optional<std::filesystem::path>& shader_dir)
    : gl_(context.gl()), tables_(std::move(tables)), sky_view_(gl::Program::compute(context, "sky_view.comp", shader_dir)),
      aerial_(gl::Program::compute(context, "aerial.comp", shader_dir)) {
  const atmosphere::Tables& t = *tables_;
  transmittance_ = tableTexture(gl_, t.transmittance.width, t.transmittance.height, rgbaOf(t.transmittance, false));
  irradiance_ = tableTexture(gl_, t.irradiance.width, t.irradiance.height, rgbaOf(t.irradiance, true));
  // The six planes side by side: the fluence's logarithms, then the shape.
  const atmosphere::ScatteringTable& ms = t.multiple_scattering;
  const int w = ms.fluence.width, h = ms.fluence.height;
  std::vector<float> planes(static_cast<size_t>(6) * w * h * 4);
  for (int k = 0; k < 6; ++k) {
    const std::vector<float> plane = k == 0 ? rgbaOf(ms.fluence, true) : rgbaOf(ms.shape[static_cast<size_t>(k - 1)], false);
    for (int y = 0; y < h; ++y) {
      std::copy_n(plane.begin() + static_cast<std::ptrdiff_t>(y) * w * 4, w * 4, planes.begin() + (static_cast<std::ptrdiff_t>(y) * 6 * w + k * w) * 4);
    }
  }
  scattering_ = tableTexture(gl_, 6 * w, h, planes);
  setParameters(sky_view_, t);
  setParameters(aerial_, t);
  aerial_.set("aerial_directions", unit::kAtmosphereDirections);
  context.check("atmosphere tables");
}

void AtmosphereGpu::bindTables() const {
  gl_.BindTextureUnit(unit::kAtmosphereTransmittance, transmittance_.id());
  gl_.BindTextureUnit(unit::kAtmosphereScattering, scattering_.id());
  gl_.BindTextureUnit(unit::kAtmosphereIrradiance, irradiance_.id());
}

void AtmosphereGpu::skyView(double r, double mu_s, int width, int height, int steps, bool ground_lit_by_sky, gl::Texture& light,
                            gl::Texture& mie) const {
  if (!light) light = storage(gl_, GL_TEXTURE_2D, width, 2 * height, 1);
  if (!mie) mie = storage(gl_, GL_TEXTURE_2D, width, 2 * height, 1);
  gl_.UseProgram(sky_view_.id());
  sky_view_.set("view_radius", r).set("view_sun_mu", mu_s).set("view_illuminance", atmosphere::kSolarIlluminance).set("view_steps", steps).set("ground_lit_by_sky", ground_lit_by_sky ? 1 : 0);
  gl_.ProgramUniform2i(sky_view_.id(), sky_view_.uniform("view_size"), width, height);
  bindTables();
  gl_.BindImageTexture(0, light.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  gl_.BindImageTexture(1, mie.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  gl_.DispatchCompute(static_cast<GLuint>((width + 7) / 8), static_cast<GLuint>((2 * height + 7) / 8), 1);
  gl_.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

void AtmosphereGpu::aerialPerspective(const glm::dvec3& camera, const std::vector<glm::dvec3>& directions, int width, int height,
                                      const glm::dvec3& sun, int depth, double reach, gl::Texture& inscatter, gl::Texture& transmittance) const {
  if (!inscatter) inscatter = storage(gl_, GL_TEXTURE_3D, width, height, depth);
  if (!transmittance) transmittance = storage(gl_, GL_TEXTURE_3D, width, height, depth);
  if (!directions_) {
    directions_ = gl::createTexture(gl_, GL_TEXTURE_2D);
    gl_.TextureStorage2D(directions_.id(), 1, GL_RGBA32F, width, height);
  }
  std::vector<float> d;
  d.reserve(directions.size() * 4);
  for (const glm::dvec3& v : directions) d.insert(d.end(), {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), 0.0f});
  gl_.TextureSubImage2D(directions_.id(), 0, 0, 0, width, height, GL_RGBA, GL_FLOAT, d.data());
  const atmosphere::Parameters& p = tables_->parameters;
  gl_.UseProgram(aerial_.id());
  aerial_.set("aerial_camera", glm::vec3(camera + glm::dvec3(0.0, p.bottom_radius, 0.0)))
      .set("aerial_sun", glm::vec3(sun))
      .set("aerial_reach", reach)
      .set("aerial_illuminance", atmosphere::kSolarIlluminance);
  bindTables();
  gl_.BindTextureUnit(unit::kAtmosphereDirections, directions_.id());
  gl_.BindImageTexture(0, inscatter.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  gl_.BindImageTexture(1, transmittance.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
  gl_.DispatchCompute(static_cast<GLuint>((width + 7) / 8), static_cast<GLuint>((height + 7) / 8), 1);
  gl_.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

}  // namespace dusk::scene
