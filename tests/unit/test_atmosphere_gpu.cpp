// The per-frame atmosphere tables made on the GPU (scene/atmosphere_gpu.h, shaders/common/
// atmosphere.glsl in float) against the CPU's (double) from the same baked tables: the sky-view
// table (computeSkyView, packed as the sky pass reads it) and the aerial perspective's volume
// (computeAerialPerspective), texel by texel, by day, at sunset and in twilight, from the ground,
// a cliff and a hill. The CPU's tables are themselves held to the brute force in test_atmosphere.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "dusk/atmosphere/aerial_perspective.h"
#include "dusk/atmosphere/sky_view.h"
#include "dusk/atmosphere/tables.h"
#include "dusk/gl/context.h"
#include "dusk/scene/atmosphere_gpu.h"

namespace dusk::scene {
namespace {

namespace atm = atmosphere;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::shared_ptr<const atm::Tables> defaultTables() {
  static const std::shared_ptr<const atm::Tables> tables = [] {
    auto t = std::make_shared<atm::Tables>();
    const atm::Parameters& p = t->parameters;
    t->transmittance = atm::computeTransmittance(p, 2);
    t->multiple_scattering = atm::computeMultipleScattering(p, t->transmittance, 2);
    t->irradiance = atm::computeIrradiance(p, t->transmittance, t->multiple_scattering, 2);
    return std::shared_ptr<const atm::Tables>(std::move(t));
  }();
  return tables;
}

std::vector<float> readTexture(const gl::GlApi& gl, const gl::Texture& t, size_t floats) {
  std::vector<float> out(floats);
  gl.GetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(out.size() * sizeof(float)), out.data());
  return out;
}

// Relative errors of GPU values against the CPU's, skipping what is under `floor` (no light to speak of).
struct Errors {
  double sum = 0.0, worst = 0.0;
  int n = 0;
  void add(double gpu, double cpu, double floor) {
    if (std::abs(cpu) < floor) return;
    const double e = std::abs(gpu / cpu - 1.0);
    sum += e;
    worst = std::max(worst, e);
    ++n;
  }
  double mean() const { return n ? sum / n : 0.0; }
};

// Both backends: OSMesa (the default) and EGL (the second, the one a GPU machine runs).
class GpuAtmosphere : public ::testing::TestWithParam<gl::GlBackend> {};

TEST_P(GpuAtmosphere, SkyViewMatchesTheCpu) {
  auto ctx = gl::GlContext::create(GetParam());
  const auto tables = defaultTables();
  const atm::Parameters& p = tables->parameters;
  const AtmosphereGpu gpu(*ctx, tables, {});
  constexpr int w = 32, h = 48, steps = 20;
  for (double altitude : {1.0, 150.0, 2000.0}) {
    for (double elevation : {60.0, 10.0, 2.0, -2.0, -6.0, -12.0}) {
      const double r = p.bottom_radius + altitude, mu_s = std::sin(elevation * kDeg);
      gl::Texture light, mie;
      gpu.skyView(r, mu_s, w, h, steps, true, light, mie);
      ctx->check("sky-view");
      const std::vector<float> gl_light = readTexture(ctx->gl(), light, size_t{4} * w * 2 * h), gl_mie = readTexture(ctx->gl(), mie, size_t{4} * w * 2 * h);
      const atm::SkyView view = atm::computeSkyView(p, tables->transmittance, tables->multiple_scattering, r, mu_s, 2, &tables->irradiance, w, h, steps);
      // The floor: a millionth of the table's brightest (a twilight's deep ground).
      double brightest = 0.0;
      for (const atm::SkyView::Half* half : {&view.above, &view.below}) {
        for (const glm::vec3& t : half->rest.texels) brightest = std::max(brightest, static_cast<double>(t.y));
      }
      const double floor = 1e-6 * brightest * atm::kSolarIlluminance;
      Errors errors;
      for (int half = 0; half < 2; ++half) {
        const atm::SkyView::Half& cpu = half == 0 ? view.above : view.below;
        for (int y = 0; y < h; ++y) {
          for (int x = 0; x < w; ++x) {
            const size_t k = static_cast<size_t>(y) * w + x, g = 4 * ((static_cast<size_t>(half) * h + y) * w + x);
            const double nu = view.texelNu(half == 0, x, y);
            const glm::dvec3 l = atm::kSolarIlluminance * (glm::dvec3(cpu.rest.texels[k]) + glm::dvec3(cpu.rayleigh.texels[k]) * atm::rayleighPhase(nu));
            const glm::dvec3 m = atm::kSolarIlluminance * glm::dvec3(cpu.mie.texels[k]);
            for (int c = 0; c < 3; ++c) {
              errors.add(gl_light[g + c], l[c], floor);
              errors.add(gl_mie[g + c], m[c], floor);
            }
            errors.add(gl_light[g + 3], atm::luminance(glm::dvec3(cpu.transmittance.texels[k])), 1e-6);
          }
        }
      }
      std::printf("sky-view on the GPU, %g m up, sun %g degrees: mean error %.4f%%, worst %.3f%% over %d values\n", altitude, elevation,
                  100.0 * errors.mean(), 100.0 * errors.worst, errors.n);
      EXPECT_GT(errors.n, 2 * w * h * 3);
      // Measured: means 0.001-0.007%, the worst 0.6% (the grazing rows just below the horizon, where
      // the ground's distance turns on the last digits of the view's angle).
      EXPECT_LT(errors.mean(), 2e-4) << altitude << " m, sun " << elevation;
      EXPECT_LT(errors.worst, 0.01) << altitude << " m, sun " << elevation;
    }
  }
}

TEST_P(GpuAtmosphere, AerialPerspectiveMatchesTheCpu) {
  auto ctx = gl::GlContext::create(GetParam());
  const auto tables = defaultTables();
  const AtmosphereGpu gpu(*ctx, tables, {});
  constexpr int w = 8, h = 4, depth = 32;
  constexpr double reach = 60000.0;
  // Views over a 90-degree fan, from 10 degrees down to 20 up.
  std::vector<glm::dvec3> directions;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const double az = (-45.0 + 90.0 * (i + 0.5) / w) * kDeg, el = (-10.0 + 30.0 * (j + 0.5) / h) * kDeg;
      directions.emplace_back(std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az));
    }
  }
  for (double elevation : {45.0, 3.0, -4.0}) {
    const glm::dvec3 camera(300.0, 120.0, -800.0), sun(0.0, std::sin(elevation * kDeg), -std::cos(elevation * kDeg));
    gl::Texture inscatter, transmittance;
    gpu.aerialPerspective(camera, directions, w, h, sun, depth, reach, inscatter, transmittance);
    ctx->check("aerial perspective");
    const size_t n = size_t{4} * w * h * depth;
    const std::vector<float> gl_in = readTexture(ctx->gl(), inscatter, n), gl_t = readTexture(ctx->gl(), transmittance, n);
    const atm::AerialVolume cpu = atm::computeAerialPerspective(*tables, camera, directions, w, h, sun, depth, reach, 2);
    double brightest = 0.0;
    for (const glm::vec3& l : cpu.inscatter) brightest = std::max(brightest, static_cast<double>(l.y));
    Errors light, through;
    for (size_t k = 0; k < cpu.inscatter.size(); ++k) {
      for (int c = 0; c < 3; ++c) {
        light.add(gl_in[4 * k + c], atm::kSolarIlluminance * cpu.inscatter[k][c], 1e-6 * brightest * atm::kSolarIlluminance);
        through.add(gl_t[4 * k + c], cpu.transmittance[k][c], 1e-6);
      }
    }
    std::printf("aerial perspective on the GPU, sun %g degrees: light mean error %.4f%%, worst %.3f%%; transmittance mean %.5f%%, worst %.4f%%\n",
                elevation, 100.0 * light.mean(), 100.0 * light.worst, 100.0 * through.mean(), 100.0 * through.worst);
    EXPECT_EQ(light.n, 3 * w * h * depth);
    // Measured: the light within 0.0012% (mean) and 0.016% (worst), the transmittance 0.004%.
    EXPECT_LT(light.mean(), 1e-4) << elevation;
    EXPECT_LT(light.worst, 2e-3) << elevation;
    EXPECT_LT(through.worst, 5e-4) << elevation;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, GpuAtmosphere, ::testing::Values(gl::GlBackend::kOsmesa, gl::GlBackend::kEgl),
                         [](const auto& p) { return std::string(gl::glBackendName(p.param)); });

}  // namespace
}  // namespace dusk::scene
