// The bake scheduler: bakes a scene's assets into the store, in parallel where the dependency
// graph allows it.
#pragma once

#include <vector>

#include "dusk/bake/scene.h"
#include "dusk/progress.h"
#include "dusk/store/store.h"

namespace dusk::bake {

// One asset: the store's valid entry for the recipe, or the generator's files baked into it.
store::StoreEntry fetchAsset(const store::AssetStore& store, const gen::Generator& generator, const store::Recipe& recipe,
                             const gen::GenerateContext& context, bool force);

// Bakes scene.assets[order...] (order from bakeOrder: inputs first) into store on up to `jobs`
// threads, a level of the dependency graph at a time, reporting each asset to `progress`; returns
// the entries in the same order. The first error (in that order) is rethrown once all workers are
// done, so no file is left half-written and nothing is baked from a failed input.
std::vector<store::StoreEntry> bakeAll(const store::AssetStore& store, const BakeScene& scene, const std::vector<size_t>& order, bool force,
                                       int jobs, Progress& progress);

// Copies the baked assets to `dir` under readable names (icosphere_l5.glb, ...; two assets with
// the same readable name keep their asset name as a suffix), each atomically, and writes
// index.json there: asset, generator, key, recipe and the files with their hashes. Returns the index.
nlohmann::json exportAssets(const std::filesystem::path& dir, const std::string& scene_name, const std::vector<const AssetRequest*>& assets,
                            const std::vector<store::StoreEntry>& entries);

}  // namespace dusk::bake
