// The sky pass. See sky.h; the shading is shaders/sky.frag.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "dusk/scene/sky.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "dusk/atmosphere/sky_view.h"
#include "dusk/atomic_file.h"
#include "dusk/check.h"
#include "dusk/error.h"
#include "dusk/gl/texture.h"
#include "dusk/io/draco_io.h"
#include "dusk/io/exr_io.h"

namespace dusk::scene {
namespace {

constexpr double kLimbDarkening = 0.6;  // the sun's linear limb darkening (as sky_environment's)
// The frame's sky-view table: 32 azimuths (5.6 degrees apart: the Mie phase, applied per pixel,
// carries the sharp part) by 48 rows a half (crowded at the horizon), 20 steps a ray (under 0.5% from
// the brute-force single scattering, test_atmosphere.cpp); made on the GPU (about 8 ms on llvmpipe).
constexpr int kViewWidth = 32, kViewHeight = 48, kViewSteps = 20;

// The sky-view table as the shader reads it (AtmosphereGpu::skyView): two RGBA textures, the half
// above the horizon in rows 0..h-1 of each; `light` holds the multiple scattering and the ground
// with the Rayleigh single scattering, its phase applied per texel (smooth, unlike Mie's), and the
// luminance of the transmittance along the view (for the stars and the airglow); `mie` the Mie
// single scattering without its phase, applied per pixel for a sharp aureole. Two texture reads a
// pixel instead of four.
struct SkyTextures {
  gl::Texture light, mie;
};

}  // namespace

struct SkyPass::Physical {
  const AtmosphereGpu* atmosphere;
  // By day and at night (with the stars): two programs, since llvmpipe shades both sides of a
  // branch, and the star map's lookup is a sixth of the pass.
  std::array<gl::Program, 2> programs;
  const gl::Program& program(const PassView& sample) const { return programs[sample.sun.direction.y <= 0.0 ? 1 : 0]; }
  // The sky-view table of the frame drawn last, and what it was computed for.
  mutable SkyTextures view;
  mutable double frame = -1.0, radius = 0.0;
  mutable glm::dvec3 sun{0.0}, sun_transmittance{0.0};
};

SkyPass::~SkyPass() = default;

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
  if (s.model == SkySettings::Model::kGradient) {
    gradient_ = gl::texture2D(gl_, io::readExr(assets.gradient), {"R", "G", "B", "A"}, GL_RGBA16F, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
  }
  stars_ = gl::texture2D(gl_, io::readExr(assets.stars), {"R", "G", "B"}, GL_RGBA32F, GL_REPEAT, GL_CLAMP_TO_EDGE);
  program_.set("gradient", unit::kGradient)
      .set("stars", unit::kStars)
      .set("sky_intensity", s.intensity)
      .set("star_exposure", s.star_exposure);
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
  }
  setCloudSettings(program_);
  if (s.model == SkySettings::Model::kPhysical) {
    DUSK_CHECK(assets.atmosphere != nullptr, "the physical sky needs the atmosphere's tables");
    auto variant = [&](bool stars) {
      return gl::Program(context, "sky.vert", "sky_physical.frag", shader_dir,
                         gl::GeneratedSources{{"generated/sky_stars.glsl", fmt::format("const bool kStars = {};\n", stars)}});
    };
    physical_ = std::make_unique<Physical>(Physical{assets.atmosphere, {variant(false), variant(true)}, {}});
    const atmosphere::Parameters& p = assets.atmosphere->tables().parameters;
    for (const gl::Program& program : physical_->programs) {
      program.set("sky_light", unit::kSkyLight)
          .set("sky_mie", unit::kSkyMie)
          .set("stars", unit::kStars)
          .set("view_size", glm::vec2(static_cast<float>(kViewWidth), static_cast<float>(kViewHeight)))
          .set("mie_g", static_cast<float>(p.mie_g))
          .set("solar_illuminance", static_cast<float>(atmosphere::kSolarIlluminance))
          .set("sun_angular_radius", static_cast<float>(p.sun_angular_radius))
          .set("sun_disc_cosine", static_cast<float>(std::cos(p.sun_angular_radius)))
          .set("limb_darkening", static_cast<float>(kLimbDarkening))
          .set("night_luminance", static_cast<float>(light::luminanceOfMagnitude(s.airglow)));
      setCloudSettings(program);
    }
  }
  context.check("sky set-up");
}

void SkyPass::drawPhysical(const PassView& sample) const {
  Physical& ph = *physical_;
  const atmosphere::Tables& tables = ph.atmosphere->tables();
  const atmosphere::Parameters& p = tables.parameters;
  // The camera's altitude over the ground (the planet's surface at the sea level, y = 0).
  const double r = p.bottom_radius + std::clamp(sample.placement_eye.y, 1.0, p.top_radius - p.bottom_radius - 1.0);
  if (ph.frame != sample.frame || ph.radius != r) {
    ph.atmosphere->skyView(r, sample.sun.direction.y, kViewWidth, kViewHeight, kViewSteps, true, ph.view.light, ph.view.mie);
    ph.sun_transmittance = atmosphere::transmittanceToSun(p, tables.transmittance, r, sample.sun.direction.y);
    ph.frame = sample.frame;
    ph.radius = r;
    ph.sun = sample.sun.direction;
  }
  const gl::Program& program = ph.program(sample);
  gl_.UseProgram(program.id());
  program.set("sun_direction", glm::vec3(sample.sun.direction))
      .set("sun_reference", glm::vec3(ph.sun))
      .set("horizon_zenith", static_cast<float>(atmosphere::skyViewHorizon(p, r)))
      .set("sun_transmittance", glm::vec3(ph.sun_transmittance));
  gl_.BindTextureUnit(unit::kSkyLight, ph.view.light.id());
  gl_.BindTextureUnit(unit::kSkyMie, ph.view.mie.id());
  gl_.BindTextureUnit(unit::kStars, stars_.id());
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
  const gl::Program& program = physical_ ? physical_->program(sample) : program_;
  if (physical_) {
    drawPhysical(sample);
  } else {
    gl_.UseProgram(program_.id());
    program_.set("sun_u", gradientU(sample.sun.elevation_deg));
    gl_.BindTextureUnit(unit::kGradient, gradient_.id());
    gl_.BindTextureUnit(unit::kStars, stars_.id());
  }
  program.set("rotation_projection", glm::mat4(p * glm::dmat4(glm::dmat3(v))));
  setLightUniforms(program, sample.sun, sample.eye);
  program.set("cloud_offset", glm::vec3(static_cast<float>(sample.wind.offset.x), static_cast<float>(sample.wind.offset.y),
                                        static_cast<float>(std::fmod(sample.seconds / settings_.cloud_period, 1.0))));
  if (clouds_) gl_.BindTextureUnit(unit::kClouds, clouds_.id());
  dome_.draw();
}

void SkyPass::setCloudSettings(const gl::Program& program) const {
  const SkySettings& s = settings_;
  program.set("clouds", unit::kClouds).set("cloud_amount", clouds_ ? 1.0f : 0.0f);
  if (clouds_) program.set("cloud_height", s.cloud_height).set("cloud_scale", s.cloud_scale).set("cloud_cover", s.cloud_cover).set("cloud_softness", s.cloud_softness);
}

}  // namespace dusk::scene
