// A recipe: everything that determines an asset's bytes (generator name, generator version,
// canonical parameters, seed included), and its key, xxh3-128 of the canonical serialization.
//
// The canonical serialization is compact JSON with object keys sorted by byte value and numbers in
// the shortest form that round-trips (integers as integers, floats always with a '.' or exponent),
// so equal recipes give equal keys on every machine, whatever the key order in the YAML.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace dusk::store {

struct Recipe {
  std::string generator;
  int generator_version = 1;
  nlohmann::json params = nlohmann::json::object();  // canonical parameters, seed included

  std::string canonical() const;  // {"generator":...,"params":{...},"version":N}
  std::string key() const;        // 32 hex digits
  nlohmann::json toJson() const;
};

// The number of key characters shown in tables (enough to tell assets apart at a glance).
inline constexpr size_t kShortKeyLength = 12;

}  // namespace dusk::store
