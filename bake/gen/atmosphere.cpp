#include "dusk/gen/atmosphere.h"

#include <fmt/format.h>

#include <cmath>
#include <variant>

#include <nlohmann/json.hpp>

#include "dusk/atmosphere/tables.h"
#include "dusk/error.h"
#include "dusk/io/exr_io.h"
#include "dusk/schema.h"

namespace dusk::gen {
namespace {

constexpr double kPerMm = 1e-6;  // 1/Mm in 1/m
constexpr double kKm = 1e3;
constexpr double kPi = 3.14159265358979323846;

struct Aerosol {
  double extinction;  // 1/Mm at the ground
  double albedo;      // single-scattering albedo
};

Aerosol presetAerosol(const std::string& preset, double rayleigh_green) {
  auto fromVisibility = [&](double km) { return std::log(20.0) / (km * kKm) / kPerMm - rayleigh_green; };
  if (preset == "hazy") return {fromVisibility(20.0), 0.9};
  if (preset == "polluted") return {fromVisibility(5.0), 0.8};
  return {4.440, 3.996 / 4.440};
}

const Schema<AtmosphereRecipe>& atmosphereSchema() {
  using R = AtmosphereRecipe;
  static const Schema<R> schema =
      Schema<R>()
          .choice("preset", &R::preset, {"clear", "hazy", "polluted"}, "the aerosols: clear (Earth, 166 km visibility), hazy (20 km), polluted (5 km, absorbing)")
          .number("visibility", &R::visibility, 0.5, 1000.0, "km", "meteorological optical range (5% contrast at 550 nm), setting the aerosols' extinction at the ground; overrides the preset's")
          .optional()
          .number("bottom_radius", &R::bottom_radius, 1000.0, 100000.0, "km", "the planet's radius (the ground)")
          .number("top_radius", &R::top_radius, 1000.0, 110000.0, "km", "the radius where the atmosphere ends")
          .numbers("rayleigh_scattering", &R::rayleigh_scattering, 0.0, 1000.0, "1/Mm", "air molecules' scattering at the ground (R, G, B: 680, 550, 440 nm)")
          .number("rayleigh_scale_height", &R::rayleigh_scale_height, 0.1, 100.0, "km", "air density exp(-h / H)")
          .number("mie_scattering", &R::mie_scattering, 0.0, 10000.0, "1/Mm", "aerosols' scattering at the ground; default: the preset's (or visibility's)")
          .optional()
          .number("mie_extinction", &R::mie_extinction, 0.0, 10000.0, "1/Mm", "aerosols' extinction (scattering + absorption) at the ground; default: the preset's")
          .optional()
          .number("mie_scale_height", &R::mie_scale_height, 0.05, 100.0, "km", "aerosol density exp(-h / H)")
          .number("mie_g", &R::mie_g, -0.999, 0.999, "", "Cornette-Shanks asymmetry of the aerosols' phase function")
          .numbers("ozone_absorption", &R::ozone_absorption, 0.0, 100.0, "1/Mm", "ozone's absorption at the peak of its layer (R, G, B)")
          .number("ozone_bottom", &R::ozone_bottom, 0.0, 1000.0, "km", "the ozone layer's tent starts here (density 0) ...")
          .number("ozone_peak", &R::ozone_peak, 0.0, 1000.0, "km", "... peaks here (1) ...")
          .number("ozone_top", &R::ozone_top, 0.0, 1000.0, "km", "... and ends here (0)")
          .number("ground_albedo", &R::ground_albedo, 0.0, 1.0, "", "Lambertian albedo of the ground under the atmosphere")
          .number("sun_angular_radius", &R::sun_angular_radius, 0.01, 5.0, "degrees", "the sun's apparent radius (0.2678: the Earth's sun)");
  return schema;
}

Image tableImage(const atmosphere::Table& t) {
  Image img;
  img.width = t.width;
  img.height = t.height;
  img.channels = {"R", "G", "B"};
  img.pixels.reserve(img.pixelCount() * 3);
  for (const glm::vec3& v : t.texels) img.pixels.insert(img.pixels.end(), {v.x, v.y, v.z});
  return img;
}

nlohmann::json parametersJson(const atmosphere::Parameters& p) {
  auto v3 = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  return {{"bottom_radius", p.bottom_radius}, {"top_radius", p.top_radius}, {"rayleigh_scattering", v3(p.rayleigh_scattering)},
          {"rayleigh_scale_height", p.rayleigh_scale_height}, {"mie_scattering", p.mie_scattering}, {"mie_extinction", p.mie_extinction},
          {"mie_scale_height", p.mie_scale_height}, {"mie_g", p.mie_g}, {"ozone_absorption", v3(p.ozone_absorption)},
          {"ozone_bottom", p.ozone_bottom}, {"ozone_peak", p.ozone_peak}, {"ozone_top", p.ozone_top},
          {"ground_albedo", p.ground_albedo}, {"sun_angular_radius", p.sun_angular_radius}};
}

atmosphere::Parameters parametersFromJson(const nlohmann::json& j) {
  auto v3 = [](const nlohmann::json& a) { return glm::dvec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()); };
  atmosphere::Parameters p;
  p.bottom_radius = j.at("bottom_radius").get<double>();
  p.top_radius = j.at("top_radius").get<double>();
  p.rayleigh_scattering = v3(j.at("rayleigh_scattering"));
  p.rayleigh_scale_height = j.at("rayleigh_scale_height").get<double>();
  p.mie_scattering = j.at("mie_scattering").get<double>();
  p.mie_extinction = j.at("mie_extinction").get<double>();
  p.mie_scale_height = j.at("mie_scale_height").get<double>();
  p.mie_g = j.at("mie_g").get<double>();
  p.ozone_absorption = v3(j.at("ozone_absorption"));
  p.ozone_bottom = j.at("ozone_bottom").get<double>();
  p.ozone_peak = j.at("ozone_peak").get<double>();
  p.ozone_top = j.at("ozone_top").get<double>();
  p.ground_albedo = j.at("ground_albedo").get<double>();
  p.sun_angular_radius = j.at("sun_angular_radius").get<double>();
  return p;
}

atmosphere::Table tableOf(const Image& img, const std::filesystem::path& file, int width, int height) {
  if (img.width != width || img.height != height || img.channelCount() != 3) {
    throw runtimeError(fmt::format("{} is not an atmosphere table: {}x{} with {} channels, expected {}x{} RGB", file.string(), img.width,
                                   img.height, img.channelCount(), width, height));
  }
  atmosphere::Table t{width, height, std::vector<glm::vec3>(img.pixelCount()), {}};
  for (size_t i = 0; i < img.pixelCount(); ++i) t.texels[i] = glm::vec3(img.pixels[i * 3], img.pixels[i * 3 + 1], img.pixels[i * 3 + 2]);
  return t;
}

}  // namespace

AtmosphereTables readAtmosphereTables(const std::vector<std::filesystem::path>& files) {
  if (files.size() != 3) throw runtimeError(fmt::format("an atmosphere asset has 3 tables, not {}", files.size()));
  AtmosphereTables out;
  const Image t = io::readExr(files[0]);
  auto it = t.attributes.find("parameters");
  if (it == t.attributes.end() || !std::holds_alternative<std::string>(it->second)) {
    throw runtimeError(fmt::format("{} has no dusk:parameters: bake it again with this version of dusk", files[0].string()));
  }
  try {
    out.parameters = parametersFromJson(nlohmann::json::parse(std::get<std::string>(it->second)));
  } catch (const nlohmann::json::exception& e) {
    throw runtimeError(fmt::format("{}: dusk:parameters is not the atmosphere's parameters: {}", files[0].string(), e.what()));
  }
  out.transmittance = tableOf(t, files[0], atmosphere::kTransmittanceWidth, atmosphere::kTransmittanceHeight);
  out.multiple_scattering = atmosphere::ScatteringTable::unpacked(
      out.parameters, tableOf(io::readExr(files[1]), files[1], 6 * atmosphere::kMultipleScatteringSize, atmosphere::kMultipleScatteringSize));
  out.irradiance = tableOf(io::readExr(files[2]), files[2], atmosphere::kIrradianceWidth, atmosphere::kIrradianceHeight);
  out.irradiance.cacheLogs();
  return out;
}

atmosphere::Parameters atmosphereParameters(const AtmosphereRecipe& r) {
  atmosphere::Parameters p;
  p.bottom_radius = r.bottom_radius * kKm;
  p.top_radius = r.top_radius * kKm;
  p.rayleigh_scattering = r.rayleigh_scattering * kPerMm;
  p.rayleigh_scale_height = r.rayleigh_scale_height * kKm;
  Aerosol a = presetAerosol(r.preset, r.rayleigh_scattering.y);
  if (r.visibility) a.extinction = std::log(20.0) / (*r.visibility * kKm) / kPerMm - r.rayleigh_scattering.y;
  const double extinction = r.mie_extinction.value_or(a.extinction);
  p.mie_extinction = extinction * kPerMm;
  p.mie_scattering = r.mie_scattering.value_or(a.albedo * extinction) * kPerMm;
  p.mie_scale_height = r.mie_scale_height * kKm;
  p.mie_g = r.mie_g;
  p.ozone_absorption = r.ozone_absorption * kPerMm;
  p.ozone_bottom = r.ozone_bottom * kKm;
  p.ozone_peak = r.ozone_peak * kKm;
  p.ozone_top = r.ozone_top * kKm;
  p.ground_albedo = r.ground_albedo;
  p.sun_angular_radius = r.sun_angular_radius * kPi / 180.0;
  return p;
}

Generator atmosphereGenerator() {
  Generator g;
  g.name = "atmosphere";
  g.version = 6;  // 3: the ground's part in the multiple-scattering transfer; 4: iterated orders with the light's moments; 5: the first order from directions crowded at the horizon; 6: 256 directions, rows crowded at the ground
  g.summary = "The physical atmosphere's tables (Bruneton 2017, Hillaire 2020): transmittance 256x64, multiple scattering (iterated orders, fluence and angular moments) 6x32x32 and the sky's irradiance 64x16, float RGB EXR per unit solar irradiance.";
  g.params = atmosphereSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"transmittance.exr", "multiple_scattering.exr", "irradiance.exr"}; };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    const AtmosphereRecipe r = atmosphereSchema().decode(p);
    if (r.top_radius <= r.bottom_radius + 1.0) {
      throw map.error("top_radius", fmt::format("{} km must be above bottom_radius {} km by at least 1 km", r.top_radius, r.bottom_radius));
    }
    if (!(r.ozone_bottom < r.ozone_peak && r.ozone_peak < r.ozone_top)) {
      throw map.error("ozone_peak", fmt::format("the ozone tent needs ozone_bottom < ozone_peak < ozone_top (got {}, {}, {} km)",
                                                r.ozone_bottom, r.ozone_peak, r.ozone_top));
    }
    if (r.visibility && (r.mie_extinction || r.mie_scattering)) {
      throw map.error("visibility", "give either visibility or the Mie coefficients (mie_extinction, mie_scattering), not both");
    }
    if (r.visibility && std::log(20.0) / (*r.visibility * kKm) / kPerMm <= r.rayleigh_scattering.y) {
      throw map.error("visibility", fmt::format("{} km is beyond what air alone allows ({:.0f} km with rayleigh_scattering's green {} /Mm)",
                                                *r.visibility, std::log(20.0) / (r.rayleigh_scattering.y * kPerMm) / kKm, r.rayleigh_scattering.y));
    }
    const atmosphere::Parameters m = atmosphereParameters(r);
    if (m.mie_scattering > m.mie_extinction * (1.0 + 1e-12)) {
      throw map.error(r.mie_scattering ? "mie_scattering" : "mie_extinction",
                      fmt::format("Mie scattering {:.4g}/Mm exceeds the extinction {:.4g}/Mm (extinction = scattering + absorption)",
                                  m.mie_scattering / kPerMm, m.mie_extinction / kPerMm));
    }
  };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    const atmosphere::Parameters p = atmosphereParameters(atmosphereSchema().decode(j));
    const atmosphere::Table transmittance = atmosphere::computeTransmittance(p, ctx.jobs);
    const atmosphere::ScatteringTable ms = atmosphere::computeMultipleScattering(p, transmittance, ctx.jobs);
    Image t = tableImage(transmittance);
    t.attributes = {{"generator", std::string("atmosphere")}, {"table", std::string("transmittance")},
                    {"parameters", parametersJson(p).dump()},
                    {"u", std::string("distance to the top of the atmosphere, Bruneton 2017")},
                    {"v", std::string("distance to the horizon, Bruneton 2017")}};
    io::writeExrDirect(sink.file("transmittance.exr"), t);
    Image m = tableImage(ms.packed());
    m.attributes = {{"generator", std::string("atmosphere")}, {"table", std::string("multiple_scattering")},
                    {"u", std::string("sun zenith cosine * 0.5 + 0.5")}, {"v", std::string("altitude / atmosphere height")},
                    {"planes", std::string("six 32x32 planes side by side: F / (4 pi) (Hillaire 2020 Psi_ms), then J_up / F, J_sun / F, "
                                           "M_up,up / F, M_sun,sun / F, M_up,sun / F (the light's angular moments)")},
                    {"units", std::string("per unit solar irradiance and unit scattering coefficient")}};
    io::writeExrDirect(sink.file("multiple_scattering.exr"), m);
    Image e = tableImage(atmosphere::computeIrradiance(p, transmittance, ms, ctx.jobs));
    e.attributes = {{"generator", std::string("atmosphere")}, {"table", std::string("irradiance")},
                    {"u", std::string("sun zenith cosine * 0.5 + 0.5")}, {"v", std::string("altitude / atmosphere height")},
                    {"units", std::string("the sky's light on a horizontal surface per unit solar irradiance (the sun's direct light excluded)")}};
    io::writeExrDirect(sink.file("irradiance.exr"), e);
  };
  g.exportName = [](const Params& p) { return fmt::format("atmosphere_{}", p["preset"].get<std::string>()); };
  return g;
}

}  // namespace dusk::gen
