// Benchmarks of the bake kernels: noise per sample, the cloud volumes, the atmosphere's tables and
// a sky HDRI (scripts/bench.sh bake).
#include <benchmark/benchmark.h>

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>

#include "dusk/artifact_sink.h"
#include "dusk/atmosphere/aerial_perspective.h"
#include "dusk/atmosphere/sky_view.h"
#include "dusk/atmosphere/tables.h"
#include "dusk/config.h"
#include "dusk/gen/registry.h"
#include "dusk/gen/cloud_volume.h"
#include "dusk/noise/noise.h"
#include "dusk/noise/random.h"

namespace dusk {
namespace {

// 4-octave fBm over a 256 x 64 x 4 block (3D) or a 256 x 256 one (2D), a row at a time (how the
// generators sample). Reported: per_sample, the time per sample on one core (single-threaded).
template <int Dims, typename MakeOne>
void fbmPerSample(benchmark::State& state, MakeOne make_one) {
  noise::FbmParams p;
  p.octaves = 4;
  auto make = [&](int o, int scale) { return make_one(noise::hash(1, o), 16 * scale); };
  noise::Fbm<decltype(make_one(0, 1)), decltype(make)> fbm(p, make);
  std::vector<float> row(256);
  const float step = 16.0f / 256.0f;
  const int rows = Dims == 3 ? 64 : 256, slices = Dims == 3 ? 4 : 1;
  float sum = 0;
  for (auto _ : state) {
    for (int z = 0; z < slices; ++z) {
      for (int y = 0; y < rows; ++y) {
        if constexpr (Dims == 3) {
          fbm.row(0.5f * step, step, 256, row.data(), (y + 0.5f) * step, (z + 0.5f) * step);
        } else {
          fbm.row(0.5f * step, step, 256, row.data(), (y + 0.5f) * step);
        }
        sum += row[y];
      }
    }
  }
  benchmark::DoNotOptimize(sum);
  const double samples = static_cast<double>(state.iterations()) * slices * rows * 256;
  state.SetItemsProcessed(static_cast<int64_t>(samples));
  state.counters["per_sample"] = benchmark::Counter(samples, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ValueFbm4_3D(benchmark::State& state) {
  fbmPerSample<3>(state, [](uint64_t seed, int period) { return noise::ValueNoise3(seed, period, period, period); });
}
BENCHMARK(BM_ValueFbm4_3D);

void BM_PerlinFbm4_3D(benchmark::State& state) {
  fbmPerSample<3>(state, [](uint64_t seed, int period) { return noise::PerlinNoise3(seed, period, period, period); });
}
BENCHMARK(BM_PerlinFbm4_3D);

void BM_ValueFbm4_2D(benchmark::State& state) {
  fbmPerSample<2>(state, [](uint64_t seed, int period) { return noise::ValueNoise2(seed, period, period); });
}
BENCHMARK(BM_ValueFbm4_2D);

void BM_PerlinFbm4_2D(benchmark::State& state) {
  fbmPerSample<2>(state, [](uint64_t seed, int period) { return noise::PerlinNoise2(seed, period, period); });
}
BENCHMARK(BM_PerlinFbm4_2D);

void BM_NubisShape128(benchmark::State& state) {
  gen::NubisParams p;
  p.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(gen::nubisShape(p));
}
BENCHMARK(BM_NubisShape128)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReportClouds64(benchmark::State& state) {
  gen::ReportCloudParams p;
  p.jobs = 2;
  for (auto _ : state) benchmark::DoNotOptimize(gen::reportClouds(p));
}
BENCHMARK(BM_ReportClouds64)->Unit(benchmark::kMillisecond)->UseRealTime();

// The default atmosphere's tables as the `atmosphere` generator bakes them (target: under 5 s on
// 2 cores), on 1 and 2 threads.
void BM_AtmosphereTables(benchmark::State& state) {
  const atmosphere::Parameters p;
  const int jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const atmosphere::Table t = atmosphere::computeTransmittance(p, jobs);
    const atmosphere::ScatteringTable ms = atmosphere::computeMultipleScattering(p, t, jobs);
    benchmark::DoNotOptimize(atmosphere::computeIrradiance(p, t, ms, jobs));
  }
}
BENCHMARK(BM_AtmosphereTables)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The CPU's sky-view table and aerial perspective at the renderer's sizes (32x48 a half, 20 steps a
// ray; 32x18x32 froxels to 60 km), on 2 threads, the sun at 20 degrees: the reference that the
// renderer's GPU tables are held to (scene/atmosphere_gpu.h; their cost is in the render bench's
// pass times).
void BM_FrameAtmosphere(benchmark::State& state) {
  atmosphere::Tables tables;
  tables.transmittance = atmosphere::computeTransmittance(tables.parameters, 2);
  tables.multiple_scattering = atmosphere::computeMultipleScattering(tables.parameters, tables.transmittance, 2);
  tables.irradiance = atmosphere::computeIrradiance(tables.parameters, tables.transmittance, tables.multiple_scattering, 2);
  const double mu_s = std::sin(20.0 * 3.14159265358979323846 / 180.0), r = tables.parameters.bottom_radius + 150.0;
  const glm::dvec3 sun(std::sqrt(1.0 - mu_s * mu_s), mu_s, 0.0);
  std::vector<glm::dvec3> directions;
  for (int j = 0; j < 18; ++j) {
    for (int i = 0; i < 32; ++i) directions.push_back(glm::normalize(glm::dvec3((i - 15.5) / 32.0, (j - 8.5) / 32.0 - 0.1, -1.0)));
  }
  const std::string part = state.range(0) == 0 ? "sky-view" : "aerial";
  for (auto _ : state) {
    if (state.range(0) == 0) {
      benchmark::DoNotOptimize(atmosphere::computeSkyView(tables.parameters, tables.transmittance, tables.multiple_scattering, r, mu_s, 2,
                                                          &tables.irradiance, 32, 48, 20));
    } else {
      benchmark::DoNotOptimize(atmosphere::computeAerialPerspective(tables, glm::dvec3(0.0, 150.0, 0.0), directions, 32, 18, sun, 32, 60000.0, 2));
    }
  }
  state.SetLabel(part);
}
BENCHMARK(BM_FrameAtmosphere)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Files in a folder, as the store hands them out.
struct FolderSink : ArtifactSink {
  explicit FolderSink(std::filesystem::path d) : dir(std::move(d)) {}
  std::filesystem::path dir;
  std::vector<std::filesystem::path> files;
  std::filesystem::path file(std::string_view name) override { return files.emplace_back(dir / std::string(name)); }
};

gen::Params paramsOf(const char* generator, const std::string& yaml) {
  const ConfigDocument doc = loadConfigString(yaml, "bench.yaml");
  return gen::readParams(*gen::findGenerator(generator), ConfigMap::root(doc));
}

// One 2048x1024 float HDRI of the default atmosphere with the sun at 10 degrees, written as EXR
// (target: under 2 s on 2 cores), on 1 and 2 threads.
void BM_SkyEnvironment2048(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("dusk_bench_sky_{}", ::getpid());
  std::filesystem::create_directories(dir);
  gen::GenerateContext ctx;
  ctx.jobs = static_cast<int>(state.range(0));
  FolderSink tables(dir);
  gen::findGenerator("atmosphere")->generate(paramsOf("atmosphere", "preset: clear\n"), ctx, tables);
  ctx.input_files["atmosphere"] = tables.files;
  const gen::Params hdri = paramsOf("sky_environment", "sun_elevations: [10]\nwidth: 2048\n");
  for (auto _ : state) {
    FolderSink sink(dir);
    gen::findGenerator("sky_environment")->generate(hdri, ctx, sink);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SkyEnvironment2048)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace dusk

BENCHMARK_MAIN();
