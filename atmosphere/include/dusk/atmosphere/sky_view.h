// The sky seen from one altitude with the sun at one elevation: Hillaire 2020's sky-view table
// (S. Hillaire, "A Scalable and Production Ready Sky and Atmosphere Rendering Technique", EGSR
// 2020, section 5.3), computed here on the CPU with skyLight (tables.h) and with the phase functions
// kept out of the single scattering (Bruneton's split of the Rayleigh and Mie parts), so that the
// sun's aureole is as sharp as the Mie phase whatever the table's size.
//
// The sky is symmetric about the sun's vertical, so u covers the azimuth from the sun's, 0..180
// degrees, in `width` columns (texel centres at both ends). Above and below the horizon are two
// tables, so that the sky and the ground never blend: rows x in [0, 1] map the zenith angle as
// theta = theta_h (1 - (1 - x)^2) above (x = 1 at the horizon) and theta = theta_h + (pi - theta_h) x^2
// below (x = 0 at the horizon), theta_h the geometric horizon at the altitude (Hillaire's mapping:
// rows crowd where the sky changes fastest, at the horizon).
#pragma once

#include "dusk/atmosphere/tables.h"

namespace dusk::atmosphere {

struct SkyView {
  Parameters p;
  double r = 0.0, mu_s = 0.0;
  struct Half {
    Table rayleigh, mie, rest;
    Table transmittance;  // along the view, to the top (or the ground)
  };
  Half above, below;
  // The radiance (per unit solar irradiance, 1/sr) toward zenith cosine mu at azimuth phi
  // (radians) from the sun's.
  glm::dvec3 radiance(double mu, double phi) const;
  // The same as SkyLight's parts, for a caller that applies its own phase functions.
  SkyLight light(double mu, double phi) const;
  // The cosine between the sun and the view direction of texel (x, y) of the half above (or below)
  // the horizon.
  double texelNu(bool above, int x, int y) const;
};

inline constexpr int kSkyViewWidth = 64, kSkyViewHeight = 64;  // each half

// The zenith angle of the geometric horizon at radius r, and a zenith angle's row coordinate x in
// [0, 1] in its half (the mapping above).
double skyViewHorizon(const Parameters& p, double r);
double skyViewRow(double theta, double theta_h);
// The inverse: the zenith angle of row coordinate x in the half above (or below) the horizon.
double skyViewZenith(bool above, double x, double theta_h);
// The cosine between the sun (zenith cosine mu_s) and a view of zenith cosine mu at azimuth phi
// (radians) from the sun's.
double viewSunCosine(double mu, double mu_s, double phi);

// Over `jobs` threads; the result does not depend on `jobs`.
// ground_irradiance: as skyLight's (the ground lit by the sky as well), or null.
SkyView computeSkyView(const Parameters& p, const Table& transmittance, const ScatteringTable& ms, double r, double mu_s, int jobs,
                       const Table* ground_irradiance = nullptr, int width = kSkyViewWidth, int height = kSkyViewHeight, int steps = 64);

}  // namespace dusk::atmosphere
