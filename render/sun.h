// The sun for a time of day, simple orbit mode: the sun circles the sky once a day on a circle
// tilted by the latitude, at a fixed declination (0 = equinox). Hour angle H = 15° · (hours - 12),
// sin(elevation) = sin φ sin δ + cos φ cos δ cos H; azimuth measured from north, eastward.
// World frame: Y up, north = -Z, east = +X.
//
// Light: the direct sun colour is its irradiance through the atmosphere, per channel
// exp(-τ · m) with optical depths τ = (0.10, 0.17, 0.32) (blue scatters most: warm, then red
// light near the horizon) and Kasten & Young's (1989) air mass m; it fades to 0 between 0° and -2°
// of elevation. Ambient light follows the same transmittance, with a faint night floor.
// (NREL's SPA real solar position is not implemented yet.)
#pragma once

#include <glm/vec3.hpp>

namespace dusk::render {

struct Sun {
  double elevation_deg = 0;
  double azimuth_deg = 0;     // from north, eastward
  glm::dvec3 direction{0.0};  // toward the sun
  glm::dvec3 color{0.0};      // direct light, scene-linear
  glm::dvec3 ambient{0.0};
};

struct SunOrbit {
  double latitude_deg = 35.0;
  double declination_deg = 0.0;
  double intensity = 3.0;          // scene-linear irradiance of the sun at the zenith
  double ambient = 0.35;           // sky light at noon
  double night_ambient = 0.004;
};

Sun sunAt(const SunOrbit& orbit, double hours);

}  // namespace dusk::render
