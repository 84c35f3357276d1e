#include "dusk/gen/registry.h"

#include <fmt/format.h>

#include "dusk/gen/cloud_volume.h"
#include "dusk/gen/icosphere.h"
#include "dusk/gen/materials.h"
#include "dusk/gen/normal_map.h"
#include "dusk/gen/sky_gradient.h"
#include "dusk/gen/star_field.h"
#include "dusk/gen/terrain.h"

namespace dusk::gen {

const std::vector<Generator>& generators() {
  static const std::vector<Generator> kAll = {icosphereGenerator(),        starFieldGenerator(),    cloudVolumeGenerator(),
                                                    islandHeightmapGenerator(), heightmapFileGenerator(), terrainMeshGenerator(), normalMapGenerator(),
                                                    skyGradientGenerator(), terrainMaterialsGenerator(), grassBladesGenerator(),
                                                    waterNormalsGenerator()};
  return kAll;
}

const Generator* findGenerator(std::string_view name) {
  for (const Generator& g : generators()) {
    if (g.name == name) return &g;
  }
  return nullptr;
}

std::vector<std::string> generatorNames() {
  std::vector<std::string> names;
  for (const Generator& g : generators()) names.push_back(g.name);
  return names;
}

Params readParams(const Generator& generator, const ConfigMap& map, Params* locals) {
  Params params = Params::object();
  for (const ParamSpec& p : generator.params) {
    switch (p.type) {
      case ParamType::kInt:
        params[p.name] = map.integer(p.name, static_cast<int64_t>(p.min), static_cast<int64_t>(p.max),
                                     p.fallback.get<int64_t>());
        break;
      case ParamType::kFloat:
        params[p.name] = map.number(p.name, p.min, p.max, p.fallback.get<double>());
        break;
      case ParamType::kBool:
        params[p.name] = map.boolean(p.name, p.fallback.get<bool>());
        break;
      case ParamType::kString:
        params[p.name] = p.fallback.is_null() ? map.string(p.name) : map.string(p.name, p.fallback.get<std::string>());
        break;
      case ParamType::kChoice:
        params[p.name] = map.choice(p.name, p.choices, p.fallback.get<std::string>());
        break;
      case ParamType::kColor:
        params[p.name] = map.numbers(p.name, 3, p.min, p.max, p.fallback.get<std::vector<double>>());
        break;
      case ParamType::kAsset:
        params[p.name] = p.fallback.is_null() ? map.string(p.name) : map.string(p.name, p.fallback.get<std::string>());
        break;
    }
  }
  Params scratch = Params::object();
  if (generator.check) generator.check(map, params, locals ? *locals : scratch);
  return params;
}

namespace {

std::string typeName(const ParamSpec& p) {
  switch (p.type) {
    case ParamType::kInt:
      return fmt::format("integer {}..{}", static_cast<int64_t>(p.min), static_cast<int64_t>(p.max));
    case ParamType::kFloat:
      return fmt::format("number {}..{}", p.min, p.max);
    case ParamType::kBool:
      return "boolean";
    case ParamType::kString:
      return "string";
    case ParamType::kChoice: {
      std::string s;
      for (const std::string& c : p.choices) s += (s.empty() ? "" : " \\| ") + c;
      return s;
    }
    case ParamType::kColor:
      return fmt::format("3 numbers {}..{}", p.min, p.max);
    case ParamType::kAsset: {
      std::string s;
      for (const std::string& c : p.choices) s += (s.empty() ? "" : ", ") + c;
      return "asset (" + s + ")";
    }
  }
  return "";
}

}  // namespace

std::string schemaMarkdown() {
  std::string out;
  for (const Generator& g : generators()) {
    out += fmt::format("### `{}` (version {})\n\n{}{}\n\n", g.name, g.version, g.summary,
                       g.seeded ? " Uses the scene `seed` (or the asset's own `seed`)." : "");
    out += "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";
    for (const ParamSpec& p : g.params) {
      std::string def = p.fallback.is_null() ? "required" : p.fallback.is_string() ? p.fallback.get<std::string>() : p.fallback.dump();
      out += fmt::format("| `{}` | {} | `{}` | {} | {} |\n", p.name, typeName(p), def, p.unit.empty() ? "-" : p.unit, p.doc);
    }
    out += "\n";
  }
  return out;
}

nlohmann::json schemaJson() {
  nlohmann::json out = nlohmann::json::array();
  for (const Generator& g : generators()) {
    nlohmann::json params = nlohmann::json::array();
    for (const ParamSpec& p : g.params) {
      nlohmann::json j = {{"name", p.name}, {"type", typeName(p)}, {"default", p.fallback}, {"unit", p.unit}, {"doc", p.doc}};
      params.push_back(j);
    }
    out.push_back({{"name", g.name}, {"version", g.version}, {"summary", g.summary}, {"seeded", g.seeded}, {"params", params}});
  }
  return out;
}

}  // namespace dusk::gen
