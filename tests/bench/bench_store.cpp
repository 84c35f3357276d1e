// Benchmarks of the bake front end: what a warm `dusk bake` spends its time on.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "dusk/bake/scene.h"
#include "dusk/bake/scheduler.h"
#include "dusk/store/store.h"

namespace dusk::bake {

using namespace dusk::store;
namespace {

void BM_ReadDefaultScene(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(readBakeScene(defaultScene(), {"render"}));
}
BENCHMARK(BM_ReadDefaultScene);

// A bake section of N assets (one mapping of N keys): reading it must grow linearly (the key
// index makes lookups, locations and the duplicate check log-time; it was quadratic).
void BM_ReadManyAssets(benchmark::State& state) {
  std::string text = "bake:\n";
  for (int64_t i = 0; i < state.range(0); ++i) text += "  a" + std::to_string(i) + ": {generator: icosphere, level: 0}\n";
  for (auto _ : state) benchmark::DoNotOptimize(readBakeScene(loadConfigString(text, "many.yaml")));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ReadManyAssets)->RangeMultiplier(4)->Range(1 << 10, 1 << 16)->Complexity(benchmark::oNLogN)->Unit(benchmark::kMillisecond);

void BM_RecipeKey(benchmark::State& state) {
  Recipe recipe = readBakeScene(defaultScene(), {"render"}).assets[0].recipe;
  for (auto _ : state) benchmark::DoNotOptimize(recipe.key());
}
BENCHMARK(BM_RecipeKey);

// A cache hit: manifest read, size and content hash check of every file.
void BM_CachedLookup(benchmark::State& state) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "dusk-bench-store";
  std::filesystem::remove_all(dir);
  AssetStore store(dir);
  const AssetRequest req = readBakeScene(defaultScene(), {"render"}).assets[0];
  StoreEntry entry = fetchAsset(store, *req.generator, req.recipe, {}, false);
  for (auto _ : state) benchmark::DoNotOptimize(fetchAsset(store, *req.generator, req.recipe, {}, false));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * entry.totalBytes()));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_CachedLookup)->Unit(benchmark::kMicrosecond);

// A cold bake of the default sky dome (icosphere level 5, Draco + glb).
void BM_BakeIcosphereL5(benchmark::State& state) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "dusk-bench-bake";
  AssetStore store(dir);
  const AssetRequest req = readBakeScene(defaultScene(), {"render"}).assets[0];
  for (auto _ : state) benchmark::DoNotOptimize(fetchAsset(store, *req.generator, req.recipe, {}, true));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_BakeIcosphereL5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dusk::bake

BENCHMARK_MAIN();
