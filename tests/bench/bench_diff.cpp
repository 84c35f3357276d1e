// Benchmarks of the comparison kernels behind `dusk diff` (reading excluded; scripts/bench.sh
// times the whole command on 1920x1080 RGBA half EXRs).
#include <benchmark/benchmark.h>

#include "dusk/diff/compare.h"
#include "dusk/diff/flip.h"
#include "dusk/noise/random.h"

namespace dusk::diff {

using namespace dusk::noise;
namespace {

Image noiseImage(int w, int h, uint64_t seed) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = {"R", "G", "B", "A"};
  noise::Rng rng(seed);
  img.pixels.resize(img.pixelCount() * 4);
  for (float& v : img.pixels) v = rng.uniform();
  return img;
}

void BM_Compare1080pRgba(benchmark::State& state) {
  Image a = noiseImage(1920, 1080, 1), b = noiseImage(1920, 1080, 2);
  CompareOptions o;
  o.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(compareImages(a, b, o));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 1920 * 1080);
}
BENCHMARK(BM_Compare1080pRgba)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_FlipLdr(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<float> a = linearRgb(noiseImage(n, n, 3), false), b = linearRgb(noiseImage(n, n, 4), false);
  FlipOptions o;
  o.jobs = 2;
  for (auto _ : state) benchmark::DoNotOptimize(flipLdr(a, b, n, n, o));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * n * n);
}
BENCHMARK(BM_FlipLdr)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dusk::diff

BENCHMARK_MAIN();
