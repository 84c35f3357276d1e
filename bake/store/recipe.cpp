#include "dusk/store/recipe.h"

#include "dusk/hash.h"

namespace dusk::store {

nlohmann::json Recipe::toJson() const {
  // nlohmann::json objects are std::map-ordered, so dump() is already key-sorted.
  return {{"generator", generator}, {"version", generator_version}, {"params", params}};
}

std::string Recipe::canonical() const { return toJson().dump(-1, ' ', false, nlohmann::json::error_handler_t::strict); }

std::string Recipe::key() const { return hashBytes(canonical()).hex(); }

}  // namespace dusk::store
