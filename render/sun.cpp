#include "render/sun.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dusk::render {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Sun sunAt(const SunOrbit& o, double hours) {
  const double phi = o.latitude_deg * kDeg, delta = o.declination_deg * kDeg, h = (hours - 12.0) * 15.0 * kDeg;
  const double sin_e = std::sin(phi) * std::sin(delta) + std::cos(phi) * std::cos(delta) * std::cos(h);
  const double e = std::asin(std::clamp(sin_e, -1.0, 1.0));
  // Azimuth from north through east: atan2(east, north) components of the direction.
  const double east = -std::cos(delta) * std::sin(h);
  const double north = std::cos(phi) * std::sin(delta) - std::sin(phi) * std::cos(delta) * std::cos(h);
  double az = std::atan2(east, north) / kDeg;
  if (az < 0) az += 360.0;
  Sun s;
  s.elevation_deg = e / kDeg;
  s.azimuth_deg = az;
  const double ce = std::cos(e);
  s.direction = glm::dvec3(ce * std::sin(az * kDeg), std::sin(e), -ce * std::cos(az * kDeg));
  // Kasten & Young (1989) relative air mass; undefined below the horizon, held there.
  const double e_deg = std::max(s.elevation_deg, -1.0);
  const double m = 1.0 / (std::sin(std::max(e_deg, 0.0) * kDeg) + 0.50572 * std::pow(e_deg + 6.07995, -1.6364));
  const glm::dvec3 tau(0.10, 0.17, 0.32);
  const glm::dvec3 transmit(std::exp(-tau.x * m), std::exp(-tau.y * m), std::exp(-tau.z * m));
  const double fade = std::clamp((s.elevation_deg + 2.0) / 2.0, 0.0, 1.0);
  s.color = o.intensity * fade * transmit;
  const double sky = std::clamp((s.elevation_deg + 6.0) / 16.0, 0.0, 1.0);  // civil twilight to 10°
  s.ambient = o.ambient * sky * glm::dvec3(std::sqrt(transmit.x), std::sqrt(transmit.y), std::sqrt(transmit.z)) +
              glm::dvec3(o.night_ambient * 0.8, o.night_ambient * 0.9, o.night_ambient * 1.2);
  return s;
}

}  // namespace dusk::render
