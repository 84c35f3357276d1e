// The atmosphere's precomputed tables (Hillaire 2020's set, with Bruneton 2017's parametrisation of
// the transmittance), as the `atmosphere` generator bakes them and the renderer samples them:
//
// - transmittance, 256x64: the transmittance from a point at radius r along direction mu to the
//   top of the atmosphere, for rays above the horizon. u follows the distance to the top between
//   its extremes, v the distance to the horizon (Bruneton 2017, "GetTransmittanceTextureUvFromRMu"),
//   which puts texels where the transmittance changes fastest: at the horizon and near the ground.
// - irradiance, 64x16: the sky's light on a horizontal surface (Bruneton's indirect irradiance).
// - multiple scattering, 32x32: the light of every order that reaches a point (there to be
//   scattered once more toward the viewer: orders >= 2 of what the viewer sees), per unit solar
//   irradiance, as Hillaire's Psi_ms (section 5.5: u = mu_s * 0.5 + 0.5, the sun's zenith cosine;
//   his v = altitude / atmosphere height, here its square root, rows crowded at the ground) but
//   with its orders iterated instead of summed as Hillaire's geometric series, and with the
//   light's angular shape: besides the fluence, its first and second angular moments (five
//   numbers, by symmetry about the sun's vertical), so that the last scattering toward the viewer
//   applies the Rayleigh phase exactly and the Mie phase to its second Legendre term, where
//   Hillaire assumes an isotropic phase (ScatteringTable below).
//
// Texels are sampled at their centres (Bruneton's GetTextureCoordFromUnitRange); values are RGB
// floats, per unit solar irradiance.
#pragma once

#include <array>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "dusk/atmosphere/model.h"

namespace dusk::atmosphere {

// A table of RGB floats, row-major, row 0 at v = 0; bilinear sampling clamped to the edges.
struct Table {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> texels;
  glm::vec3 at(int x, int y) const { return texels[static_cast<size_t>(y) * width + x]; }
  glm::vec3 sample(glm::dvec2 uv) const;
  // Bilinear in the logarithm: for light that falls exponentially between texels (the sun's
  // below the horizon), where linear interpolation overestimates several times. Uses the texels'
  // logarithms when cacheLogs() has made them (the tables that are sampled so: multiple
  // scattering and irradiance, as computed or read), else takes them on the fly.
  glm::dvec3 sampleLog(glm::dvec2 uv) const;
  void cacheLogs();
  std::vector<glm::dvec3> log_texels;
};

// The (sun, altitude) tables' u: mu_s * 0.5 + 0.5 (Hillaire's; a mapping crowded toward the
// horizon, sign(mu_s) sqrt(|mu_s|), was tried: better at sunset, worse in twilight).
double sunCoordinate(double mu_s);
// The (sun, altitude) tables' v: the square root of the altitude over the atmosphere's height, so
// that rows crowd toward the ground, where the sun's light changes fastest with height at sunset
// and in twilight (32 rows: 100 m apart at the ground, 6 km at the top).
double altitudeCoordinate(const Parameters& p, double r);

// Unit range [0, 1] <-> texture coordinates of texel centres (and back) for a size of n texels.
double textureCoordFromUnitRange(double x, int n);
double unitRangeFromTextureCoord(double u, int n);

// The multiple-scattering table. At each (r, mu_s) the light L(w) arriving from the directions w,
// integrated over the sphere: the fluence F = integral of L, the first moment J = integral of L w
// and the second M = integral of L w w^T, in the point's frame (up; the horizontal toward the sun;
// their normal, across which the light is symmetric, so that J has two components and M four, one
// of them given by trace M = F). `fluence` holds F / (4 pi) (Hillaire's Psi_ms, sampled in the
// logarithm); `shape` the ratios J_up / F, J_sun / F, M_up,up / F, M_sun,sun / F and M_up,sun / F
// (sampled linearly). The light scattered toward a view direction v is then, for a phase function
// of Legendre coefficients chi_1, chi_2 (each 1 for l = 0), F / (4 pi) (1 + 3 chi_1 J.v / F +
// 5/2 chi_2 (3 v.M.v / F - 1)): exact for Rayleigh (chi_1 = 0, chi_2 = 1/10), the Mie phase's first
// three Legendre terms. Baked as one 192x32 table, the six 32x32 planes side by side.
struct ScatteringTable {
  Table fluence;
  std::array<Table, 5> shape;
  double mie_chi1 = 0.0, mie_chi2 = 0.0;  // the Mie phase's Legendre coefficients
  bool empty() const { return fluence.texels.empty(); }
  Table packed() const;
  static ScatteringTable unpacked(const Parameters& p, const Table& packed);
  // The light scattered per unit length toward the view direction `view` at y (from the planet's
  // centre) with the sun along `sun`, by the medium m there (per unit solar irradiance).
  glm::dvec3 inscattered(const Parameters& p, const glm::dvec3& y, const glm::dvec3& sun, const glm::dvec3& view, const Medium& m) const;
};

// The phase function's Legendre coefficient chi_l = 2 pi integral of P(nu) P_l(nu) dnu (l = 1, 2)
// for the Cornette-Shanks phase of asymmetry g.
double miePhaseLegendre(double g, int l);

// An atmosphere as the bake stores it and the renderer reads it: its parameters and three tables.
struct Tables {
  Parameters parameters;
  Table transmittance;
  ScatteringTable multiple_scattering;
  Table irradiance;
};

inline constexpr int kTransmittanceWidth = 256;
inline constexpr int kTransmittanceHeight = 64;
inline constexpr int kMultipleScatteringSize = 32;
inline constexpr int kIrradianceWidth = 64;
inline constexpr int kIrradianceHeight = 16;

glm::dvec2 transmittanceUv(const Parameters& p, double r, double mu);
void transmittanceRMu(const Parameters& p, glm::dvec2 uv, double& r, double& mu);

// Computed over `jobs` threads; the result does not depend on `jobs`.
Table computeTransmittance(const Parameters& p, int jobs, int width = kTransmittanceWidth, int height = kTransmittanceHeight);
// The table's transmittance to the top of the atmosphere from (r, mu), mu above the horizon.
glm::dvec3 transmittanceToTop(const Parameters& p, const Table& transmittance, double r, double mu);
// The transmittance to the sun from (r, mu_s): the table's, times the fraction of the sun's disc
// above the horizon (Bruneton's smooth step over the disc's angular size).
glm::dvec3 transmittanceToSun(const Parameters& p, const Table& transmittance, double r, double mu_s);

// The multiple-scattering table by iterated orders: the light scattered once (the true phase
// functions; Mie's lobe from directions drawn about the sun) and reflected once by the sunlit
// ground, then `orders` - 1 more orders, each scattered with the phase functions applied to the
// previous order's moments and reflected by the ground, and the rest as the geometric series of the
// last two orders' ratio; `directions` per point on the sphere (a square number: in twilight the
// light comes from the thin sunlit layer near the horizon, which 64 directions saw 10% dim at -12
// degrees), `steps` per ray.
ScatteringTable computeMultipleScattering(const Parameters& p, const Table& transmittance, int jobs, int size = kMultipleScatteringSize,
                                          int directions = 256, int steps = 20, int orders = 5);
// Psi_ms at (r, mu_s): the fluence over 4 pi.
glm::dvec3 multipleScattering(const Parameters& p, const ScatteringTable& ms, double r, double mu_s);

// The sky's light on a horizontal surface (Bruneton's indirect irradiance, per unit solar
// irradiance): the cosine-weighted integral of skyRadiance over the upper hemisphere at radius r
// with the sun at zenith cosine mu_s, on `zenith` x `azimuth` midpoint cells (the sun's direct
// light is not included: it is the transmittance to the sun times mu_s). The table is 64x16:
// u = mu_s * 0.5 + 0.5, v = sqrt(altitude / atmosphere height) (sunCoordinate, altitudeCoordinate).
glm::dvec3 skyIrradiance(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, double r, double mu_s, int zenith = 16,
                         int azimuth = 16);
Table computeIrradiance(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, int jobs, int width = kIrradianceWidth,
                        int height = kIrradianceHeight);
glm::dvec3 irradiance(const Parameters& p, const Table& table, double r, double mu_s);

// The sky's radiance (per unit solar irradiance, 1/sr) seen from radius r along a direction of
// zenith cosine mu, with the sun at zenith cosine mu_s and nu the cosine between the view and the
// sun: the sun's light scattered once (Rayleigh and Mie phases, the sun's transmittance from the
// table, the Earth's shadow) plus Hillaire's multiple scattering (eq. 10: sigma_s Psi_ms), marched
// over `steps` segments (growing as t = length s^2: short near the viewer, where the air is dense)
// to the top of the atmosphere or to the ground, whose sunlit Lambertian
// reflection is added (Hillaire 2020, eq. 1-3). Pass an empty `ms` for single scattering only.
glm::dvec3 skyRadiance(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, double r, double mu, double mu_s, double nu,
                       int steps = 64);

// skyRadiance's parts, with the phase functions kept out of the single scattering (Bruneton's
// split: along a ray nu is constant, so radiance = rayleigh P_R(nu) + mie P_M(nu) + rest), and the
// transmittance along the ray to where it leaves the atmosphere or meets the ground. With
// `ground_irradiance` (the irradiance table) the ground is lit by the sky too, not only the sun
// (Bruneton's ground; skyRadiance's sunlit ground is the one the tables are computed with).
struct SkyLight {
  glm::dvec3 rayleigh{0.0}, mie{0.0};  // single scattering without its phase function
  glm::dvec3 rest{0.0};                // multiple scattering and the sunlit ground
  glm::dvec3 transmittance{1.0};
  glm::dvec3 radiance(const Parameters& p, double nu) const;
};
SkyLight skyLight(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, double r, double mu, double mu_s, double nu,
                  int steps = 64, const Table* ground_irradiance = nullptr);

}  // namespace dusk::atmosphere
