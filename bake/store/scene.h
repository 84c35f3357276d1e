// The bake part of a scene file: which assets to bake, with which generator and parameters.
//
//   seed: 7                 # scene seed, used by every seeded generator (default 1)
//   bake:
//     sky_dome:             # asset name: [a-z][a-z0-9_]*
//       generator: icosphere  # default: the asset name
//       seed: 11            # optional, seeded generators only: overrides the scene seed
//       level: 5            # generator parameters, see docs/config.md
//
// Top-level keys starting with "x-" are ignored, so that they can hold YAML anchors:
//   x-sphere: &sphere {generator: icosphere, level: 4}
// Other top-level sections (render, camera, ...) belong to later stages; until they exist they
// are unknown keys.
#pragma once

#include <string>
#include <vector>

#include "bake/core/config.h"
#include "bake/store/recipe.h"

namespace dusk::bake {

struct AssetRequest {
  std::string name;
  const Generator* generator = nullptr;
  Recipe recipe;
  SourceLocation where;
};

struct BakeScene {
  std::string name;  // the config's name as given
  int64_t seed = 1;
  std::vector<AssetRequest> assets;  // in document order
};

// Reads the bake section of a scene; every problem is a config Error (exit 2).
BakeScene readBakeScene(const ConfigDocument& doc);

// The embedded default scene (configs/island.yaml).
ConfigDocument defaultScene();

}  // namespace dusk::bake
