// The sky-view table of sky_view.h (Hillaire 2020, section 5.3, with Bruneton's split of the phases).
#include "dusk/atmosphere/sky_view.h"

#include <algorithm>
#include <cmath>

#include "dusk/parallel.h"

namespace dusk::atmosphere {
namespace {

constexpr double kPi = 3.14159265358979323846;


// Zenith angle <-> row coordinate x in [0, 1] of each half.
double aboveZenith(double x, double theta_h) { return theta_h * (1.0 - (1.0 - x) * (1.0 - x)); }
double belowZenith(double x, double theta_h) { return theta_h + (kPi - theta_h) * x * x; }
double aboveRow(double theta, double theta_h) { return 1.0 - std::sqrt(std::clamp(1.0 - theta / theta_h, 0.0, 1.0)); }
double belowRow(double theta, double theta_h) { return std::sqrt(std::clamp((theta - theta_h) / (kPi - theta_h), 0.0, 1.0)); }

glm::dvec3 sampled(const Table& t, double u, double v) {
  return glm::dvec3(t.sample({textureCoordFromUnitRange(u, t.width), textureCoordFromUnitRange(v, t.height)}));
}

}  // namespace

double skyViewHorizon(const Parameters& p, double r) { return kPi - std::asin(std::clamp(p.bottom_radius / r, 0.0, 1.0)); }
double skyViewRow(double theta, double theta_h) { return theta < theta_h ? aboveRow(theta, theta_h) : belowRow(theta, theta_h); }
double viewSunCosine(double mu, double mu_s, double phi) {
  const double sin_v = std::sqrt(std::max(0.0, 1.0 - mu * mu)), sin_s = std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
  return std::clamp(mu * mu_s + sin_v * sin_s * std::cos(phi), -1.0, 1.0);
}

double skyViewZenith(bool above, double x, double theta_h) {
  // The horizon rows look just past it, on their own side.
  return above ? std::min(aboveZenith(x, theta_h), theta_h - 1e-6) : std::max(belowZenith(x, theta_h), theta_h + 1e-6);
}

SkyView computeSkyView(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, double r, double mu_s, int jobs,
                       const Table* ground_irradiance, int width, int height, int steps) {
  SkyView view;
  view.p = p;
  view.r = r;
  view.mu_s = mu_s;
  const double theta_h = skyViewHorizon(p, r);
  for (SkyView::Half* half : {&view.above, &view.below}) {
    for (Table* t : {&half->rayleigh, &half->mie, &half->rest, &half->transmittance}) *t = Table{width, height, std::vector<glm::vec3>(static_cast<size_t>(width) * height), {}};
  }
  parallelFor(static_cast<size_t>(2 * height), jobs, [&](size_t row) {
    const bool above = static_cast<int>(row) < height;
    const int y = static_cast<int>(row) % height;
    SkyView::Half& half = above ? view.above : view.below;
    const double x = static_cast<double>(y) / (height - 1);
    const double theta = skyViewZenith(above, x, theta_h);
    const double mu = std::cos(theta);
    for (int i = 0; i < width; ++i) {
      const double nu = viewSunCosine(mu, mu_s, kPi * i / (width - 1));
      const SkyLight l = skyLight(p, transmittance, ms, r, mu, mu_s, nu, steps, ground_irradiance);
      const size_t k = static_cast<size_t>(y) * width + i;
      half.rayleigh.texels[k] = glm::vec3(l.rayleigh);
      half.mie.texels[k] = glm::vec3(l.mie);
      half.rest.texels[k] = glm::vec3(l.rest);
      half.transmittance.texels[k] = glm::vec3(l.transmittance);
    }
  });
  return view;
}

SkyLight SkyView::light(double mu, double phi) const {
  const double theta_h = skyViewHorizon(p, r);
  const double theta = std::acos(std::clamp(mu, -1.0, 1.0));
  const bool is_above = theta < theta_h;
  const Half& half = is_above ? above : below;
  const double v = skyViewRow(theta, theta_h);
  double a = std::fmod(std::abs(phi), 2.0 * kPi);
  if (a > kPi) a = 2.0 * kPi - a;
  const double u = a / kPi;
  SkyLight l;
  l.rayleigh = sampled(half.rayleigh, u, v);
  l.mie = sampled(half.mie, u, v);
  l.rest = sampled(half.rest, u, v);
  l.transmittance = sampled(half.transmittance, u, v);
  return l;
}

glm::dvec3 SkyView::radiance(double mu, double phi) const { return light(mu, phi).radiance(p, viewSunCosine(mu, mu_s, phi)); }

double SkyView::texelNu(bool is_above, int x, int y) const {
  const Half& half = is_above ? above : below;
  const double theta = skyViewZenith(is_above, static_cast<double>(y) / (half.rest.height - 1), skyViewHorizon(p, r));
  return viewSunCosine(std::cos(theta), mu_s, kPi * x / (half.rest.width - 1));
}

}  // namespace dusk::atmosphere
