// The atmosphere's tables (tables.h). Transmittance: E. Bruneton, "Precomputed Atmospheric
// Scattering: a New Implementation" (2017), functions.glsl: GetTransmittanceTextureUvFromRMu and its
// inverse, GetTransmittanceToSun. Multiple scattering: S. Hillaire, "A Scalable and Production Ready
// Sky and Atmosphere Rendering Technique", EGSR 2020, section 5.5 (eq. 5-9): the second order L_2
// and the transfer f_ms from 64 directions around each point, Psi_ms = L_2 / (1 - f_ms).
#include "dusk/atmosphere/tables.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

#include "dusk/parallel.h"

namespace dusk::atmosphere {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Points on the ground sit this far above it, so their rays start inside the atmosphere (Hillaire's
// PLANET_RADIUS_OFFSET).
constexpr double kGroundOffset = 10.0;
// Light below this (per unit solar irradiance) is no light: the floor of log-domain interpolation.
constexpr double kTinyLight = 1e-30;

double safeSqrt(double x) { return std::sqrt(std::max(x, 0.0)); }

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

glm::dvec3 sampleSunAltitude(const Parameters& p, const Table& table, double r, double mu_s) {
  const double v = altitudeCoordinate(p, r);
  const double u = sunCoordinate(mu_s);
  return table.sampleLog({textureCoordFromUnitRange(u, table.width), textureCoordFromUnitRange(v, table.height)});
}

// A march along the ray from `origin` (on the y axis) in direction w, to the top of the atmosphere
// or to the ground, over `steps` segments growing along the ray (t = length s^2: short where the air
// is dense, near the start). Each segment calls f(medium, weight, y, r, mu_s) at its midpoint, weight
// being the segment's integral of the transmittance from the origin (the throughput times the
// segment's own 1 - T over its extinction: Hillaire's energy-conserving integration), y the
// midpoint (from the planet's centre) and r, mu_s its radius and the sun's zenith cosine there.
struct RayEnd {
  glm::dvec3 transmittance{1.0};
  bool ground = false;
  double mu_s_ground = 0.0;  // the sun's zenith cosine where the ray meets the ground
};
template <typename F>
RayEnd march(const Parameters& p, double r, const glm::dvec3& w, const glm::dvec3& sun, int steps, F f) {
  const glm::dvec3 origin(0.0, r, 0.0);
  RayEnd end;
  end.ground = rayHitsGround(p, r, w.y);
  const double t_max = end.ground ? distanceToBottom(p, r, w.y) : distanceToTop(p, r, w.y);
  for (int k = 0; k < steps; ++k) {
    const double s0 = static_cast<double>(k) / steps, s1 = static_cast<double>(k + 1) / steps;
    const double dt = t_max * (s1 * s1 - s0 * s0);
    const glm::dvec3 y = origin + w * (0.5 * t_max * (s0 * s0 + s1 * s1));
    const double r_y = glm::length(y);
    const Medium m = mediumAt(p, r_y - p.bottom_radius);
    const glm::dvec3 step_t = glm::exp(-m.extinction * dt);
    f(m, end.transmittance * (1.0 - step_t) / m.extinction, y, r_y, glm::dot(y, sun) / r_y);
    end.transmittance *= step_t;
  }
  if (end.ground) end.mu_s_ground = glm::dot(glm::normalize(origin + w * t_max), sun);
  return end;
}

// Directions stratified over the sphere: uniformly (cos theta and phi on a side x side grid about
// the y axis), or by the Henyey-Greenstein distribution of asymmetry g about `axis` (inverse CDF in
// cos theta); pdf is the direction's density per steradian.
glm::dvec3 around(const glm::dvec3& axis, double cos_theta, double phi) {
  const glm::dvec3 a = glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
  const glm::dvec3 b = glm::cross(axis, a);
  const double sin_theta = safeSqrt(1.0 - cos_theta * cos_theta);
  return glm::normalize(axis * cos_theta + (a * std::cos(phi) + b * std::sin(phi)) * sin_theta);
}
glm::dvec3 uniformDirection(int i, int j, int side) {
  return around(glm::dvec3(0, 1, 0), 1.0 - 2.0 * (j + 0.5) / side, 2.0 * kPi * (i + 0.5) / side);
}
// Directions crowded toward the horizon, where the light scattered once changes fastest with the
// elevation (long paths, the sunset's colours): mu = t |t| for t uniform in (-1, 1); `solid_angle`
// is the direction's share of the sphere.
glm::dvec3 horizonDirection(int i, int j, int side, double& solid_angle) {
  const double t = 1.0 - 2.0 * (j + 0.5) / side;
  solid_angle = 2.0 * kPi / side * (2.0 / side) * 2.0 * std::abs(t);
  return around(glm::dvec3(0, 1, 0), t * std::abs(t), 2.0 * kPi * (i + 0.5) / side);
}
double henyeyGreenstein(double g, double nu) { return (1.0 - g * g) / (4.0 * kPi * std::pow(1.0 + g * g - 2.0 * g * nu, 1.5)); }
double henyeyGreensteinCosine(double g, double xi) {
  if (std::abs(g) < 1e-6) return 1.0 - 2.0 * xi;
  const double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * xi);
  return std::clamp((1.0 + g * g - s * s) / (2.0 * g), -1.0, 1.0);
}

// The light around a point in the frame of a table's cell (y up, the sun in the x-y plane toward
// +x): its fluence and moments (ScatteringTable) and the irradiance of a horizontal surface there.
struct LightAround {
  glm::dvec3 fluence{0.0}, j_up{0.0}, j_sun{0.0}, m_up{0.0}, m_sun{0.0}, m_up_sun{0.0}, irradiance{0.0};
  // Light arriving from w, times its solid angle.
  void add(const glm::dvec3& l, const glm::dvec3& w) {
    fluence += l;
    j_up += l * w.y;
    j_sun += l * w.x;
    m_up += l * (w.y * w.y);
    m_sun += l * (w.x * w.x);
    m_up_sun += l * (w.x * w.y);
    irradiance += l * std::max(w.y, 0.0);
  }
  void add(const LightAround& o, const glm::dvec3& k) {
    fluence += o.fluence * k;
    j_up += o.j_up * k;
    j_sun += o.j_sun * k;
    m_up += o.m_up * k;
    m_sun += o.m_sun * k;
    m_up_sun += o.m_up_sun * k;
    irradiance += o.irradiance * k;
  }
};

// Cells of a table over (mu_s, altitude) of width x height (multiple scattering, irradiance): u =
// sunCoordinate(mu_s), v = altitudeCoordinate(r), texel centres; f(r, mu_s) per cell, rows over
// `jobs` threads, row 0 at the ground.
template <typename F>
auto sunAltitudeCells(const Parameters& p, int width, int height, int jobs, F f) {
  std::vector<decltype(f(0.0, 0.0))> out(static_cast<size_t>(width) * height);
  parallelFor(static_cast<size_t>(height), jobs, [&](size_t row) {
    const int y = static_cast<int>(row);
    const double v = unitRangeFromTextureCoord((y + 0.5) / height, height);
    const double r = p.bottom_radius + kGroundOffset + v * v * (p.top_radius - p.bottom_radius - 2.0 * kGroundOffset);
    for (int x = 0; x < width; ++x) {
      const double mu_s = std::clamp(unitRangeFromTextureCoord((x + 0.5) / width, width) * 2.0 - 1.0, -1.0, 1.0);  // sunCoordinate's inverse
      out[static_cast<size_t>(y) * width + x] = f(r, mu_s);
    }
  });
  return out;
}

template <typename F>
Table sunAltitudeTable(const Parameters& p, int width, int height, int jobs, F f) {
  const std::vector<glm::dvec3> cells = sunAltitudeCells(p, width, height, jobs, f);
  Table out{width, height, std::vector<glm::vec3>(cells.begin(), cells.end()), {}};
  out.cacheLogs();
  return out;
}

}  // namespace

glm::vec3 Table::sample(glm::dvec2 uv) const {
  const double x = std::clamp(uv.x * width - 0.5, 0.0, width - 1.0);
  const double y = std::clamp(uv.y * height - 0.5, 0.0, height - 1.0);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const glm::vec3 a = at(x0, y0) * (1.0f - fx) + at(x1, y0) * fx;
  const glm::vec3 b = at(x0, y1) * (1.0f - fx) + at(x1, y1) * fx;
  return a * (1.0f - fy) + b * fy;
}

glm::dvec3 Table::sampleLog(glm::dvec2 uv) const {
  const double x = std::clamp(uv.x * width - 0.5, 0.0, width - 1.0);
  const double y = std::clamp(uv.y * height - 0.5, 0.0, height - 1.0);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
  const double fx = x - x0, fy = y - y0;
  auto log_at = [&](int i, int j) {
    if (!log_texels.empty()) return log_texels[static_cast<size_t>(j) * width + i];
    return glm::log(glm::max(glm::dvec3(at(i, j)), glm::dvec3(kTinyLight)));
  };
  const glm::dvec3 a = log_at(x0, y0) * (1.0 - fx) + log_at(x1, y0) * fx;
  const glm::dvec3 b = log_at(x0, y1) * (1.0 - fx) + log_at(x1, y1) * fx;
  const glm::dvec3 v = glm::exp(a * (1.0 - fy) + b * fy);
  return glm::dvec3(v.x <= kTinyLight ? 0.0 : v.x, v.y <= kTinyLight ? 0.0 : v.y, v.z <= kTinyLight ? 0.0 : v.z);
}

void Table::cacheLogs() {
  log_texels.resize(texels.size());
  for (size_t i = 0; i < texels.size(); ++i) log_texels[i] = glm::log(glm::max(glm::dvec3(texels[i]), glm::dvec3(kTinyLight)));
}

double sunCoordinate(double mu_s) { return std::clamp(mu_s * 0.5 + 0.5, 0.0, 1.0); }

double altitudeCoordinate(const Parameters& p, double r) {
  return std::sqrt(std::clamp((r - p.bottom_radius) / (p.top_radius - p.bottom_radius), 0.0, 1.0));
}

double textureCoordFromUnitRange(double x, int n) { return 0.5 / n + x * (1.0 - 1.0 / n); }
double unitRangeFromTextureCoord(double u, int n) { return (u - 0.5 / n) / (1.0 - 1.0 / n); }

glm::dvec2 transmittanceUv(const Parameters& p, double r, double mu) {
  const double big_h = std::sqrt(p.top_radius * p.top_radius - p.bottom_radius * p.bottom_radius);
  const double rho = safeSqrt(r * r - p.bottom_radius * p.bottom_radius);
  const double d = distanceToTop(p, r, mu);
  const double d_min = p.top_radius - r, d_max = rho + big_h;
  const double x_mu = d_max > d_min ? (d - d_min) / (d_max - d_min) : 0.0;
  return {textureCoordFromUnitRange(x_mu, kTransmittanceWidth), textureCoordFromUnitRange(rho / big_h, kTransmittanceHeight)};
}

void transmittanceRMu(const Parameters& p, glm::dvec2 uv, double& r, double& mu) {
  const double x_mu = unitRangeFromTextureCoord(uv.x, kTransmittanceWidth);
  const double x_r = unitRangeFromTextureCoord(uv.y, kTransmittanceHeight);
  const double big_h = std::sqrt(p.top_radius * p.top_radius - p.bottom_radius * p.bottom_radius);
  const double rho = big_h * x_r;
  r = std::sqrt(rho * rho + p.bottom_radius * p.bottom_radius);
  const double d_min = p.top_radius - r, d_max = rho + big_h;
  const double d = d_min + x_mu * (d_max - d_min);
  mu = d == 0.0 ? 1.0 : std::clamp((big_h * big_h - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
}

Table computeTransmittance(const Parameters& p, int jobs, int width, int height) {
  Table t{width, height, std::vector<glm::vec3>(static_cast<size_t>(width) * height), {}};
  parallelFor(static_cast<size_t>(height), jobs, [&](size_t yi) {
    const int y = static_cast<int>(yi);
    for (int x = 0; x < width; ++x) {
      double r = 0, mu = 0;
      transmittanceRMu(p, {(x + 0.5) / width, (y + 0.5) / height}, r, mu);
      t.texels[static_cast<size_t>(y) * width + x] = glm::vec3(transmittanceToTop(p, r, mu));
    }
  });
  return t;
}

glm::dvec3 transmittanceToTop(const Parameters& p, const Table& transmittance, double r, double mu) {
  return glm::dvec3(transmittance.sample(transmittanceUv(p, r, mu)));
}

glm::dvec3 transmittanceToSun(const Parameters& p, const Table& transmittance, double r, double mu_s) {
  const double sin_h = p.bottom_radius / r;
  const double cos_h = -safeSqrt(1.0 - sin_h * sin_h);
  const double visible = smoothstep(-sin_h * p.sun_angular_radius, sin_h * p.sun_angular_radius, mu_s - cos_h);
  if (visible <= 0.0) return glm::dvec3(0.0);
  return transmittanceToTop(p, transmittance, r, std::max(mu_s, cos_h)) * visible;
}

namespace {

// The Lambertian ground's radiance under the direct sun at zenith cosine mu_s.
glm::dvec3 sunlitGround(const Parameters& p, const Table& transmittance, double mu_s) {
  return transmittanceToSun(p, transmittance, p.bottom_radius, mu_s) * std::max(mu_s, 0.0) * (p.ground_albedo / kPi);
}

// The cells' light as a ScatteringTable (fluence over 4 pi; the moments over the fluence).
ScatteringTable scatteringTable(int size, const std::vector<LightAround>& cells, double chi1, double chi2) {
  ScatteringTable t;
  const auto plane = [&] { return Table{size, size, std::vector<glm::vec3>(cells.size()), {}}; };
  t.fluence = plane();
  for (Table& s : t.shape) s = plane();
  for (size_t k = 0; k < cells.size(); ++k) {
    const LightAround& c = cells[k];
    const glm::dvec3 f = glm::max(c.fluence, glm::dvec3(kTinyLight));
    t.fluence.texels[k] = glm::vec3(c.fluence * kIsotropicPhase);
    // Where there is no light, that of an isotropic field (J = 0, M = F / 3 on the diagonal).
    const bool dark = c.fluence.x <= kTinyLight && c.fluence.y <= kTinyLight && c.fluence.z <= kTinyLight;
    t.shape[0].texels[k] = dark ? glm::vec3(0.0f) : glm::vec3(c.j_up / f);
    t.shape[1].texels[k] = dark ? glm::vec3(0.0f) : glm::vec3(c.j_sun / f);
    t.shape[2].texels[k] = dark ? glm::vec3(1.0f / 3.0f) : glm::vec3(c.m_up / f);
    t.shape[3].texels[k] = dark ? glm::vec3(1.0f / 3.0f) : glm::vec3(c.m_sun / f);
    t.shape[4].texels[k] = dark ? glm::vec3(0.0f) : glm::vec3(c.m_up_sun / f);
  }
  t.fluence.cacheLogs();
  t.mie_chi1 = chi1;
  t.mie_chi2 = chi2;
  return t;
}

}  // namespace

double miePhaseLegendre(double g, int l) {
  // Midpoint rule in nu, 1e-4 apart: ten cells across the forward peak (1 - g wide) at g = 0.999.
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double nu = -1.0 + 2.0 * (i + 0.5) / n;
    const double legendre = l == 1 ? nu : 0.5 * (3.0 * nu * nu - 1.0);
    sum += miePhase(g, nu) * legendre;
  }
  return 2.0 * kPi * sum * (2.0 / n);
}

Table ScatteringTable::packed() const {
  const int w = fluence.width, h = fluence.height;
  Table out{6 * w, h, std::vector<glm::vec3>(static_cast<size_t>(6) * w * h), {}};
  for (int plane = 0; plane < 6; ++plane) {
    const Table& t = plane == 0 ? fluence : shape[plane - 1];
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) out.texels[static_cast<size_t>(y) * out.width + plane * w + x] = t.at(x, y);
    }
  }
  return out;
}

ScatteringTable ScatteringTable::unpacked(const Parameters& p, const Table& packed) {
  const int w = packed.width / 6, h = packed.height;
  ScatteringTable t;
  for (int plane = 0; plane < 6; ++plane) {
    Table& out = plane == 0 ? t.fluence : t.shape[plane - 1];
    out = Table{w, h, std::vector<glm::vec3>(static_cast<size_t>(w) * h), {}};
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) out.texels[static_cast<size_t>(y) * w + x] = packed.at(plane * w + x, y);
    }
  }
  t.fluence.cacheLogs();
  t.mie_chi1 = miePhaseLegendre(p.mie_g, 1);
  t.mie_chi2 = miePhaseLegendre(p.mie_g, 2);
  return t;
}

glm::dvec3 ScatteringTable::inscattered(const Parameters& p, const glm::dvec3& y, const glm::dvec3& sun, const glm::dvec3& view,
                                        const Medium& m) const {
  const double r = glm::length(y);
  const glm::dvec3 up = y / r;
  const double mu_s = glm::dot(up, sun);
  glm::dvec3 toward_sun = sun - up * mu_s;
  const double horizontal = glm::length(toward_sun);
  // The sun at the zenith or the nadir: the light is symmetric about the vertical, any horizontal will do.
  toward_sun = horizontal > 1e-9 ? toward_sun / horizontal : glm::normalize(glm::cross(up, std::abs(up.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1)));
  const double v_up = glm::dot(view, up), v_sun = glm::dot(view, toward_sun);
  const double v_across = std::max(0.0, 1.0 - v_up * v_up - v_sun * v_sun);
  const double vr = altitudeCoordinate(p, r);
  // One bilinear footprint for the six planes: the fluence in the logarithm, the shape linearly.
  const int w = fluence.width, h = fluence.height;
  const double x = std::clamp(sunCoordinate(mu_s) * (w - 1), 0.0, w - 1.0);
  const double yy = std::clamp(vr * (h - 1), 0.0, h - 1.0);
  const int x0 = std::min(static_cast<int>(x), w - 2), y0 = std::min(static_cast<int>(yy), h - 2);
  const double fx = x - x0, fy = yy - y0;
  const size_t k00 = static_cast<size_t>(y0) * w + x0, k10 = k00 + 1, k01 = k00 + w, k11 = k01 + 1;
  const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  const auto lerp = [&](const Table& t) {
    return glm::dvec3(t.texels[k00]) * w00 + glm::dvec3(t.texels[k10]) * w10 + glm::dvec3(t.texels[k01]) * w01 + glm::dvec3(t.texels[k11]) * w11;
  };
  const std::vector<glm::dvec3>& logs = fluence.log_texels;
  const glm::dvec3 psi_log = logs[k00] * w00 + logs[k10] * w10 + logs[k01] * w01 + logs[k11] * w11;
  glm::dvec3 psi = glm::exp(psi_log);
  for (int c = 0; c < 3; ++c) psi[c] = psi[c] <= kTinyLight ? 0.0 : psi[c];
  const glm::dvec3 j_up = lerp(shape[0]), j_sun = lerp(shape[1]), m_up = lerp(shape[2]), m_sun = lerp(shape[3]), m_up_sun = lerp(shape[4]);
  // v.M.v / F and J.v / F, trace M = F giving the component across.
  const glm::dvec3 q = m_up * (v_up * v_up) + m_sun * (v_sun * v_sun) + (1.0 - m_up - m_sun) * v_across + m_up_sun * (2.0 * v_up * v_sun);
  const glm::dvec3 j = j_up * v_up + j_sun * v_sun;
  const glm::dvec3 rayleigh = psi * (1.0 + 0.25 * (3.0 * q - 1.0));
  const glm::dvec3 mie = glm::max(psi * (1.0 + 3.0 * mie_chi1 * j + 2.5 * mie_chi2 * (3.0 * q - 1.0)), glm::dvec3(0.0));
  return m.rayleigh * rayleigh + m.mie * mie;
}

ScatteringTable computeMultipleScattering(const Parameters& p, const Table& transmittance, int jobs, int size, int directions, int steps,
                                          int orders) {
  const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(directions))));
  const double n = static_cast<double>(side) * side, g = p.mie_g;
  const double chi1 = miePhaseLegendre(g, 1), chi2 = miePhaseLegendre(g, 2);
  // The light scattered once (true phase functions) or reflected once by the sunlit ground,
  // around the point (r, mu_s).
  auto first = [&](double r, double mu_s) {
    const glm::dvec3 sun(safeSqrt(1.0 - mu_s * mu_s), mu_s, 0.0);
    LightAround out;
    for (int i = 0; i < side; ++i) {
      for (int j = 0; j < side; ++j) {
        // Rayleigh's light and the ground's from directions crowded at the horizon ...
        double solid_angle = 0.0;
        const glm::dvec3 w = horizonDirection(i, j, side, solid_angle);
        glm::dvec3 rayleigh(0.0);
        const RayEnd end = march(p, r, w, sun, steps, [&](const Medium& m, const glm::dvec3& weight, const glm::dvec3&, double r_y, double mu_s_y) {
          rayleigh += weight * m.rayleigh * transmittanceToSun(p, transmittance, r_y, mu_s_y);
        });
        glm::dvec3 l = rayleigh * rayleighPhase(glm::dot(w, sun));
        if (end.ground) l += end.transmittance * sunlitGround(p, transmittance, end.mu_s_ground);
        out.add(l * solid_angle, w);
        // ... the aerosols' (a narrow forward lobe) from directions drawn about the sun.
        const double nu = henyeyGreensteinCosine(g, (j + 0.5) / side);
        const glm::dvec3 w_mie = around(sun, nu, 2.0 * kPi * (i + 0.5) / side);
        glm::dvec3 mie(0.0);
        march(p, r, w_mie, sun, steps, [&](const Medium& m, const glm::dvec3& weight, const glm::dvec3&, double r_y, double mu_s_y) {
          mie += weight * m.mie * transmittanceToSun(p, transmittance, r_y, mu_s_y);
        });
        out.add(mie * (miePhase(g, nu) / henyeyGreenstein(g, nu) / n), w_mie);
      }
    }
    return out;
  };
  // The light of the next order around (r, mu_s): the previous order's light `light` scattered
  // toward the point by the phase functions (through its moments) along every direction, and the
  // ground's radiance `ground` (over mu_s) where a direction meets it.
  auto next = [&](const ScatteringTable& light, const Table& ground, double r, double mu_s) {
    const glm::dvec3 sun(safeSqrt(1.0 - mu_s * mu_s), mu_s, 0.0);
    LightAround out;
    for (int i = 0; i < side; ++i) {
      for (int j = 0; j < side; ++j) {
        const glm::dvec3 w = uniformDirection(i, j, side);
        glm::dvec3 l(0.0);
        const RayEnd end = march(p, r, w, sun, steps, [&](const Medium& m, const glm::dvec3& weight, const glm::dvec3& y, double, double) {
          l += weight * light.inscattered(p, y, sun, w, m);
        });
        if (end.ground) l += end.transmittance * sampleSunAltitude(p, ground, p.bottom_radius, end.mu_s_ground);
        out.add(l * (4.0 * kPi / n), w);
      }
    }
    return out;
  };
  // The ground's Lambertian radiance (albedo / pi times the irradiance) from the cells' bottom row.
  auto groundOf = [&](const std::vector<LightAround>& cells) {
    Table ground{size, 1, std::vector<glm::vec3>(static_cast<size_t>(size)), {}};
    for (int x = 0; x < size; ++x) ground.texels[x] = glm::vec3(cells[x].irradiance * (p.ground_albedo / kPi));
    ground.cacheLogs();
    return ground;
  };
  std::vector<LightAround> order = sunAltitudeCells(p, size, size, jobs, first);
  std::vector<LightAround> sum = order, before;
  for (int k = 2; k <= orders; ++k) {
    const ScatteringTable light = scatteringTable(size, order, chi1, chi2);
    const Table ground = groundOf(order);
    before = std::move(order);
    order = sunAltitudeCells(p, size, size, jobs, [&](double r, double mu_s) { return next(light, ground, r, mu_s); });
    for (size_t c = 0; c < sum.size(); ++c) sum[c].add(order[c], glm::dvec3(1.0));
  }
  // The orders past the last as the geometric series of the last two's ratio.
  if (orders > 1) {
    for (size_t c = 0; c < sum.size(); ++c) {
      const glm::dvec3 q = glm::clamp(order[c].fluence / glm::max(before[c].fluence, glm::dvec3(kTinyLight)), 0.0, 0.9);
      sum[c].add(order[c], q / (1.0 - q));
    }
  }
  return scatteringTable(size, sum, chi1, chi2);
}

glm::dvec3 multipleScattering(const Parameters& p, const ScatteringTable& ms, double r, double mu_s) {
  return sampleSunAltitude(p, ms.fluence, r, mu_s);
}

SkyLight skyLight(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, double r, double mu, double mu_s, double nu,
                  int steps, const Table* ground_irradiance) {
  // The view in the x-y plane (y up, the point on the y axis); the sun placed to give mu_s and nu.
  const double sin_v = safeSqrt(1.0 - mu * mu);
  const glm::dvec3 view(sin_v, mu, 0.0);
  const double sun_x = sin_v > 1e-9 ? (nu - mu * mu_s) / sin_v : 0.0;
  const glm::dvec3 sun(sun_x, mu_s, safeSqrt(1.0 - sun_x * sun_x - mu_s * mu_s));
  SkyLight out;
  const RayEnd end = march(p, r, view, sun, steps, [&](const Medium& m, const glm::dvec3& weight, const glm::dvec3& y, double r_y, double mu_s_y) {
    const glm::dvec3 sun_t = transmittanceToSun(p, transmittance, r_y, mu_s_y);
    out.rayleigh += weight * sun_t * m.rayleigh;
    out.mie += weight * sun_t * m.mie;
    if (!ms.empty()) out.rest += weight * ms.inscattered(p, y, sun, view, m);
  });
  if (end.ground) {
    glm::dvec3 light = transmittanceToSun(p, transmittance, p.bottom_radius, end.mu_s_ground) * std::max(end.mu_s_ground, 0.0);
    if (ground_irradiance) light += irradiance(p, *ground_irradiance, p.bottom_radius, end.mu_s_ground);
    out.rest += end.transmittance * light * p.ground_albedo / kPi;
  }
  out.transmittance = end.transmittance;
  return out;
}

glm::dvec3 SkyLight::radiance(const Parameters& p, double nu) const { return rayleigh * rayleighPhase(nu) + mie * miePhase(p.mie_g, nu) + rest; }

glm::dvec3 skyRadiance(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, double r, double mu, double mu_s, double nu,
                       int steps) {
  return skyLight(p, transmittance, ms, r, mu, mu_s, nu, steps).radiance(p, nu);
}

glm::dvec3 skyIrradiance(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, double r, double mu_s, int zenith, int azimuth) {
  // E = integral over the hemisphere of L cos(theta) d(omega), in cells of equal theta and phi
  // steps: d(omega) = sin(theta) d(theta) d(phi). The sun in the x-y plane, views around it.
  const glm::dvec3 sun(safeSqrt(1.0 - mu_s * mu_s), mu_s, 0.0);
  const double d_theta = 0.5 * kPi / zenith, d_phi = 2.0 * kPi / azimuth;
  glm::dvec3 sum(0.0);
  for (int i = 0; i < zenith; ++i) {
    const double theta = (i + 0.5) * d_theta;
    const double mu = std::cos(theta);
    for (int j = 0; j < azimuth; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const glm::dvec3 view(std::sin(theta) * std::cos(phi), mu, std::sin(theta) * std::sin(phi));
      sum += skyRadiance(p, transmittance, ms, r, mu, mu_s, glm::dot(view, sun), 32) * mu * std::sin(theta) * d_theta * d_phi;
    }
  }
  return sum;
}

Table computeIrradiance(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, int jobs, int width, int height) {
  return sunAltitudeTable(p, width, height, jobs, [&](double r, double mu_s) { return skyIrradiance(p, transmittance, ms, r, mu_s); });
}

glm::dvec3 irradiance(const Parameters& p, const Table& table, double r, double mu_s) { return sampleSunAltitude(p, table, r, mu_s); }

}  // namespace dusk::atmosphere
