// The sky_environment generator; see sky_environment.h. The sun's limb darkening is the linear law
// I(mu) / I(0) = 1 - u (1 - mu) with u = 0.6, the visible-band coefficient of Allen's Astrophysical
// Quantities (4th ed., 14.7), normalised so that the disc's light is the direct sun's.
#include "dusk/gen/sky_environment.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include "dusk/astro/spa.h"
#include "dusk/astro/utc.h"
#include "dusk/atmosphere/sky_view.h"
#include "dusk/gen/atmosphere.h"
#include "dusk/io/exr_io.h"
#include "dusk/parallel.h"
#include "dusk/schema.h"

namespace dusk::gen {
namespace {

constexpr double kPi = 3.14159265358979323846, kDeg = kPi / 180.0;
constexpr double kLimbDarkening = 0.6;
constexpr float kHalfMax = 65504.0f;

struct SkyEnvironmentRecipe {
  std::string atmosphere;
  std::optional<std::vector<double>> sun_elevations;
  double sun_azimuth = 180.0;
  std::optional<std::vector<std::string>> utc;
  std::optional<double> latitude, longitude;
  double altitude = 2.0;
  int width = 2048;
  std::string precision = "float";
  bool sun_disc = false;
};

const Schema<SkyEnvironmentRecipe>& skyEnvironmentSchema() {
  using R = SkyEnvironmentRecipe;
  static const Schema<R> schema =
      Schema<R>()
          .asset("atmosphere", &R::atmosphere, {"atmosphere"}, "atmosphere", "the atmosphere's tables")
          .numberList("sun_elevations", &R::sun_elevations, kMaxSkyEnvironmentSuns, -90.0, 90.0, "degrees",
                      "the sun's elevations, one HDRI each (or utc)")
          .number("sun_azimuth", &R::sun_azimuth, 0.0, 360.0, "degrees", "the sun's azimuth from north toward east, with sun_elevations")
          .stringList("utc", &R::utc, kMaxSkyEnvironmentSuns, "ISO 8601 UTC instants (2026-06-21T19:30:00Z), one HDRI each, the sun from SPA at latitude/longitude")
          .number("latitude", &R::latitude, -90.0, 90.0, "degrees", "the observer's latitude, with utc")
          .optional()
          .number("longitude", &R::longitude, -180.0, 180.0, "degrees", "the observer's longitude, east positive, with utc")
          .optional()
          .number("altitude", &R::altitude, 0.0, 50000.0, "m", "the viewer's height above the ground")
          .integer("width", &R::width, 16, kMaxSkyEnvironmentWidth, "pixels", "the HDRI's width (even; the height is width / 2)")
          .choice("precision", &R::precision, {"float", "half"}, "EXR pixel type")
          .boolean("sun_disc", &R::sun_disc, "draw the sun's limb-darkened disc (engines usually add their own sun)");
  return schema;
}

struct SunPosition {
  double elevation = 0, azimuth = 0;  // degrees
  std::string utc;
};

std::vector<SunPosition> sunPositions(const SkyEnvironmentRecipe& r) {
  std::vector<SunPosition> out;
  if (r.sun_elevations) {
    for (double e : *r.sun_elevations) out.push_back({e, r.sun_azimuth, ""});
    return out;
  }
  astro::Observer observer;
  observer.latitude_deg = *r.latitude;
  observer.longitude_deg = *r.longitude;
  observer.elevation_m = r.altitude;
  for (const std::string& text : *r.utc) {
    const double seconds = static_cast<double>(*astro::parseUtc(text));
    const astro::SolarPosition p = astro::solarPosition(astro::julianDayFromUnix(seconds), astro::deltaTAt(seconds), observer);
    out.push_back({p.elevation_deg, p.azimuth_deg, text});
  }
  return out;
}

std::vector<std::string> outputNames(size_t count) {
  std::vector<std::string> names;
  for (size_t i = 0; i < count; ++i) names.push_back(fmt::format("sun_{:03d}.exr", i));
  return names;
}

size_t countOf(const Params& p) {
  if (p.contains("sun_elevations")) return p["sun_elevations"].size();
  return p.contains("utc") ? p["utc"].size() : 0;
}

// One HDRI of the sky for the sun at `sun`, seen from radius r.
// The sun's limb-darkened disc, splatted: points spread evenly over the disc's area (rings of equal
// area), each carrying its share of the sun's light through the air along its own direction, added
// to the pixel it falls in as irradiance over the pixel's solid angle. The disc's light is then the
// direct sun's at any width: spread over the pixels it covers when it is wider than one (2048 and
// up), in one pixel's worth when it is narrower, where point-sampling the pixels' centres would
// miss it or catch it whole depending on where it falls.
void addSunDisc(Image& img, const AtmosphereTables& a, double r, const glm::dvec3& to_sun) {
  const atmosphere::Parameters& p = a.parameters;
  const double alpha = p.sun_angular_radius;
  const double pixel = 2.0 * kPi / img.width;
  // Enough points for four a pixel across the disc, and at least 32 x 64.
  const int rings = std::max(32, static_cast<int>(std::ceil(4.0 * alpha / pixel))), around = 2 * rings;
  const glm::dvec3 side = glm::normalize(glm::cross(to_sun, std::abs(to_sun.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
  const glm::dvec3 up = glm::cross(side, to_sun);
  // Per unit solar irradiance: the points' shares of the limb-darkened disc's light sum to 1.
  const double norm = 1.0 - kLimbDarkening / 3.0;
  for (int i = 0; i < rings; ++i) {
    const double rho = std::sqrt((i + 0.5) / rings);  // 0 at the centre, 1 at the limb
    const double limb = 1.0 - kLimbDarkening * (1.0 - std::sqrt(1.0 - rho * rho));
    const double share = limb / norm / (static_cast<double>(rings) * around);
    for (int j = 0; j < around; ++j) {
      const double theta = 2.0 * kPi * (j + 0.5) / around, angle = rho * alpha;
      const glm::dvec3 d = glm::normalize(to_sun * std::cos(angle) + (side * std::cos(theta) + up * std::sin(theta)) * std::sin(angle));
      if (atmosphere::rayHitsGround(p, r, d.y)) continue;
      const double elevation = std::asin(std::clamp(d.y, -1.0, 1.0));
      double azimuth = std::atan2(d.x, -d.z);
      if (azimuth < 0.0) azimuth += 2.0 * kPi;
      const int x = std::min(img.width - 1, static_cast<int>(azimuth / (2.0 * kPi) * img.width));
      const int y = std::clamp(static_cast<int>((0.5 * kPi - elevation) / kPi * img.height), 0, img.height - 1);
      const double top = 0.5 * kPi - kPi * y / img.height, bottom = 0.5 * kPi - kPi * (y + 1) / img.height;
      const double solid_angle = pixel * (std::sin(top) - std::sin(bottom));
      const glm::dvec3 l = atmosphere::transmittanceToTop(p, a.transmittance, r, d.y) * (share / solid_angle * atmosphere::kSolarIlluminance);
      float* out = &img.pixels[(static_cast<size_t>(y) * img.width + x) * 3];
      for (int c = 0; c < 3; ++c) out[c] += static_cast<float>(l[c]);
    }
  }
}

Image environment(const AtmosphereTables& a, double r, const SunPosition& sun, int width, bool disc, int jobs) {
  const atmosphere::Parameters& p = a.parameters;
  const double mu_s = std::sin(sun.elevation * kDeg);
  const atmosphere::SkyView view = atmosphere::computeSkyView(p, a.transmittance, a.multiple_scattering, r, mu_s, jobs, &a.irradiance);
  const int height = width / 2;
  const glm::dvec3 to_sun(std::cos(sun.elevation * kDeg) * std::sin(sun.azimuth * kDeg), std::sin(sun.elevation * kDeg),
                          -std::cos(sun.elevation * kDeg) * std::cos(sun.azimuth * kDeg));
  Image img;
  img.width = width;
  img.height = height;
  img.channels = {"R", "G", "B"};
  img.pixels.resize(img.pixelCount() * 3);
  parallelFor(static_cast<size_t>(height), jobs, [&](size_t row) {
    const double elevation = (90.0 - 180.0 * (static_cast<double>(row) + 0.5) / height) * kDeg;
    const double mu = std::sin(elevation);
    for (int x = 0; x < width; ++x) {
      const double azimuth = 2.0 * kPi * (x + 0.5) / width;
      glm::dvec3 l = view.radiance(mu, azimuth - sun.azimuth * kDeg);
      l *= atmosphere::kSolarIlluminance;
      float* out = &img.pixels[(row * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3];
      for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(l[c]);
    }
  });
  if (disc) addSunDisc(img, a, r, to_sun);
  const glm::dvec3 direct = atmosphere::transmittanceToSun(p, a.transmittance, r, mu_s) * atmosphere::kSolarIlluminance;
  const auto e = static_cast<float>(atmosphere::kSolarIlluminance);
  img.attributes = {{"generator", std::string("sky_environment")},
                    {"units", std::string("cd/m2 per channel (Rec.709 luminance in cd/m2): radiance for a white sun of 133.8 klx")},
                    {"solar_irradiance", glm::vec3(e, e, e)},
                    {"sun_irradiance", glm::vec3(direct)},
                    {"sun_elevation", static_cast<float>(sun.elevation)},
                    {"sun_azimuth", static_cast<float>(sun.azimuth)},
                    {"layout", std::string("equirectangular: u = azimuth / 360 from north toward east (centre: south), v = (90 - elevation) / 180")}};
  if (!sun.utc.empty()) img.attributes["utc"] = sun.utc;
  return img;
}

}  // namespace

Generator skyEnvironmentGenerator() {
  Generator g;
  g.name = "sky_environment";
  g.version = 2;  // 2: the sun's disc splatted (its light kept at any width)
  g.summary = "Equirectangular HDRIs of the physical sky (radiance, cd/m2) for other engines, one per sun elevation or UTC instant, from an atmosphere asset.";
  g.params = skyEnvironmentSchema().specs();
  g.outputs = [](const Params& p) { return outputNames(countOf(p)); };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    const SkyEnvironmentRecipe r = skyEnvironmentSchema().decode(p);
    if (r.sun_elevations.has_value() == r.utc.has_value()) {
      throw map.error(r.utc ? "utc" : "sun_elevations", "give the sun's positions as either sun_elevations or utc (with latitude and longitude)");
    }
    if (r.utc) {
      if (!r.latitude) throw map.error("utc", "utc needs latitude and longitude (the observer's place)");
      if (!r.longitude) throw map.error("utc", "utc needs longitude (the observer's place, east positive)");
      for (size_t i = 0; i < r.utc->size(); ++i) {
        if (!astro::parseUtc((*r.utc)[i])) {
          throw map.error("utc", fmt::format("utc[{}] {} is not an ISO 8601 UTC time like 2026-06-21T19:30:00Z", i, (*r.utc)[i]));
        }
      }
      if (map.has("sun_azimuth")) throw map.error("sun_azimuth", "goes with sun_elevations; with utc the azimuth is the sun's own");
    } else if (r.latitude || r.longitude) {
      throw map.error(r.latitude ? "latitude" : "longitude", "latitude and longitude go with utc; sun_elevations takes sun_azimuth");
    }
    if (r.sun_disc && r.precision == "half") {
      throw map.error("sun_disc", "the sun's disc (about 1e9 cd/m2) is beyond half floats' 65504: use precision: float, or leave the disc to the engine");
    }
    if (r.width % 2 != 0) throw map.error("width", fmt::format("{} is odd: the height is width / 2, so the width must be even", r.width));
  };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    const SkyEnvironmentRecipe r = skyEnvironmentSchema().decode(j);
    const AtmosphereTables a = readAtmosphereTables(ctx.input_files.at("atmosphere"));
    const double radius = a.parameters.bottom_radius + r.altitude;
    if (radius >= a.parameters.top_radius) {
      throw runtimeError(fmt::format("altitude {} m is above the atmosphere's top ({} m)", r.altitude, a.parameters.top_radius - a.parameters.bottom_radius));
    }
    io::ExrOptions options;
    options.half = r.precision == "half";
    const std::vector<SunPosition> suns = sunPositions(r);
    const std::vector<std::string> names = outputNames(suns.size());
    for (size_t i = 0; i < suns.size(); ++i) {
      Image img = environment(a, radius, suns[i], r.width, r.sun_disc, ctx.jobs);
      // Half floats end at 65504: the aureole's core a degree from a low sun can pass it.
      if (options.half) {
        for (float& v : img.pixels) v = std::min(v, kHalfMax);
      }
      io::writeExrDirect(sink.file(names[i]), img, options);
    }
  };
  g.exportName = [](const Params& p) { return fmt::format("sky_environment_{}", p["width"].get<int>()); };
  return g;
}

}  // namespace dusk::gen
