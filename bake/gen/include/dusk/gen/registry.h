// The generator registry: every asset generator declares its name, version, parameter schema and a
// pure function from parameters to files. The schema drives config validation (readParams), the
// recipe's canonical parameters, and the config reference (`dusk schema --markdown`).
//
// A generator must be deterministic: the same parameters (seed included) give the same bytes,
// whatever GenerateContext::jobs is, on every run.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "dusk/artifact_sink.h"
#include "dusk/config.h"

namespace dusk::gen {

// kColor: three numbers (a linear RGB colour or a vector) each in min..max. kAsset: the name of
// another asset of the scene whose generator is one of `choices`; in the recipe it becomes that
// asset's key, so a change upstream rebakes everything downstream.
enum class ParamType { kInt, kFloat, kBool, kString, kChoice, kColor, kAsset };

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kInt;
  nlohmann::json fallback;  // the default value
  std::string doc;          // one line for the docs
  std::string unit;         // "m", "texels", "" ...
  double min = 0;           // kInt, kFloat: inclusive range
  double max = 0;
  std::vector<std::string> choices;  // kChoice: the values; kAsset: the allowed generators
};

struct GenerateContext {
  int jobs = 1;  // threads a generator may use; never changes the output
  // kAsset parameters: the referenced asset's primary (first) file, by parameter name.
  std::map<std::string, std::filesystem::path> inputs;
  // What check() put in `locals`: facts of this machine (absolute paths) that are not part of
  // the recipe, e.g. where a user's heightmap file is; the recipe holds its content hash.
  nlohmann::json locals = nlohmann::json::object();
};

using Params = nlohmann::json;

struct Generator {
  std::string name;
  int version = 1;      // bump whenever the output bytes of any recipe change
  std::string summary;  // one line for the docs
  bool seeded = false;  // whether the scene seed is part of the recipe
  std::vector<ParamSpec> params;
  // Extensions of the files generate() writes for these params, in order.
  std::function<std::vector<std::string>(const Params&)> outputs;
  // Cross-parameter checks beyond the schema's ranges; throws map.error(key, ...). May add to the
  // params (they are the recipe) and to locals (not part of the recipe, see GenerateContext).
  std::function<void(const ConfigMap& map, Params& params, Params& locals)> check;
  std::function<void(const Params&, const GenerateContext&, ArtifactSink&)> generate;
  // Readable base name for --export, e.g. "icosphere_l5".
  std::function<std::string(const Params&)> exportName;
};

const std::vector<Generator>& generators();
const Generator* findGenerator(std::string_view name);
std::vector<std::string> generatorNames();

// Reads every parameter of the schema from map (defaults for absent keys), runs the generator's
// check, and returns the canonical parameter object (kAsset parameters hold the asset name until
// the scene resolves them). Unknown keys are left for map.finish().
Params readParams(const Generator& generator, const ConfigMap& map, Params* locals = nullptr);

// The parameter reference of every generator as Markdown (docs/config.md embeds it) or JSON.
std::string schemaMarkdown();
nlohmann::json schemaJson();

}  // namespace dusk::gen
