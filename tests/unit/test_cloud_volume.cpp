// cloud_volume: tiling in x, y and z, ranges and statistics, determinism (also across jobs),
// the curl map's zero divergence, the atlas layout, the EXR files, and bad parameters.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "dusk/bake/scene.h"
#include "dusk/bake/scheduler.h"
#include "dusk/gen/cloud_volume.h"
#include "dusk/io/exr_io.h"
#include "dusk/store/store.h"
#include "test_support.h"

namespace dusk::gen {

using namespace dusk::bake;
using namespace dusk::store;
namespace {

using ::testing::HasSubstr;

// Mean |difference| across the wrap-around (last texel to first) against the mean across the
// interior lines at the same lattice phase (every `phase` texels, where all octaves' lattice lines
// meet), over all rows along an axis.
void expectTilesAlong(const std::vector<Volume>& volumes, size_t c, int axis, int phase) {
  double interior = 0, wrap = 0;
  size_t ni = 0, nw = 0;
  for (const Volume& v : volumes) {
  for (int a = 0; a < v.nx; ++a) {
    for (int b = 0; b < v.nx; ++b) {
      auto at = [&](int k) { return axis == 0 ? v.at(k, a, b, c) : axis == 1 ? v.at(a, k, b, c) : v.at(a, b, k, c); };
      wrap += std::fabs(at(0) - at(v.nx - 1));
      ++nw;
      for (int j = phase; j < v.nx; j += phase) {
        interior += std::fabs(at(j) - at(j - 1));
        ++ni;
      }
    }
  }
  }
  interior /= static_cast<double>(ni);
  wrap /= static_cast<double>(nw);
  EXPECT_NEAR(wrap / interior, 1.0, 0.3) << "channel " << c << " axis " << axis << ": wrap " << wrap << " interior " << interior;
}

struct ChannelStats {
  double min = 1e9, max = -1e9, mean = 0, variance = 0;
};
ChannelStats statsOf(const Volume& v, size_t c) {
  ChannelStats s;
  const size_t n = v.data.size() / v.channels.size();
  for (size_t i = 0; i < n; ++i) {
    double x = v.data[i * v.channels.size() + c];
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
    s.mean += x;
  }
  s.mean /= static_cast<double>(n);
  for (size_t i = 0; i < n; ++i) {
    double d = v.data[i * v.channels.size() + c] - s.mean;
    s.variance += d * d;
  }
  s.variance /= static_cast<double>(n);
  return s;
}

TEST(CloudVolume, ReportMethodTilesAndFiltersToDensity) {
  ReportCloudParams p;
  p.size = 32;
  p.cells = 8;
  p.layers = 3;
  Volume v = reportClouds(p);
  ASSERT_EQ(v.nx, 32);
  // Few lattice values per volume: pool several seeds for a stable statistic.
  std::vector<Volume> pool;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    ReportCloudParams q = p;
    q.seed = seed;
    pool.push_back(reportClouds(q));
  }
  for (int axis = 0; axis < 3; ++axis) expectTilesAlong(pool, 0, axis, 16);  // coarsest layer: 2 cells over 32 texels
  ChannelStats s = statsOf(v, 0);
  EXPECT_GE(s.min, 0.0);  // the exponential filter maps to [0, 1): clear sky is exactly 0
  EXPECT_LT(s.max, 1.0);
  EXPECT_EQ(s.min, 0.0);
  EXPECT_GT(s.variance, 1e-3);
  ReportCloudParams clear = p;
  clear.cover = 1.0f;  // no noise value exceeds full cover: no clouds at all
  EXPECT_EQ(statsOf(reportClouds(clear), 0).max, 0.0);
}

TEST(CloudVolume, NubisShapeTilesInEveryChannelAndAxis) {
  NubisParams p;
  p.shape_size = 32;
  p.shape_cells = 2;
  Volume v = nubisShape(p);
  ASSERT_EQ(v.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  for (size_t c = 0; c < 4; ++c) {
    for (int axis = 0; axis < 3; ++axis) expectTilesAlong({v}, c, axis, 16);  // base cells: 2 over 32 texels
    ChannelStats s = statsOf(v, c);
    EXPECT_GE(s.min, 0.0) << c;
    EXPECT_LE(s.max, 1.0) << c;
    EXPECT_GT(s.mean, 0.15) << c;
    EXPECT_LT(s.mean, 0.85) << c;
    EXPECT_GT(s.variance, 1e-3) << c;
  }
  // Higher channels hold higher frequencies: their neighbour differences grow.
  auto roughness = [&](size_t c) {
    double d = 0;
    for (int x = 0; x + 1 < 32; ++x) d += std::fabs(v.at(x + 1, 5, 5, c) - v.at(x, 5, 5, c));
    return d;
  };
  EXPECT_LT(roughness(1), roughness(3));
}

TEST(CloudVolume, DeterministicAcrossJobsAndSeeds) {
  NubisParams p;
  p.shape_size = 16;
  p.detail_size = 16;
  p.curl_size = 16;
  NubisParams two = p;
  two.jobs = 2;
  EXPECT_EQ(nubisShape(p).data, nubisShape(two).data);
  EXPECT_EQ(nubisDetail(p).data, nubisDetail(two).data);
  NubisParams other = p;
  other.seed = 9;
  EXPECT_NE(nubisShape(p).data, nubisShape(other).data);
  ReportCloudParams r;
  r.size = 16;
  r.cells = 4;
  r.layers = 2;
  ReportCloudParams r2 = r;
  r2.jobs = 2;
  EXPECT_EQ(reportClouds(r).data, reportClouds(r2).data);
}

TEST(CloudVolume, CurlMapIsDivergenceFreeAndTiles) {
  NubisParams p;
  p.curl_size = 64;
  Image c = curlNoise(p);
  ASSERT_EQ(c.channels, (std::vector<std::string>{"R", "G"}));
  double max_len = 0, max_div = 0;
  auto at = [&](int x, int y, size_t ch) { return c.at((x + 64) % 64, (y + 64) % 64, ch); };
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      max_len = std::max<double>(max_len, std::hypot(at(x, y, 0), at(x, y, 1)));
      double div = 0.5 * (at(x + 1, y, 0) - at(x - 1, y, 0)) + 0.5 * (at(x, y + 1, 1) - at(x, y - 1, 1));
      max_div = std::max(max_div, std::fabs(div));
    }
  }
  EXPECT_NEAR(max_len, 1.0, 1e-5);  // normalized so the longest vector is 1
  EXPECT_LT(max_div, 1e-5);
}

TEST(CloudVolume, AtlasPlacesSlicesInAPowerOfTwoGrid) {
  NubisParams p;
  p.detail_size = 16;
  p.detail_cells = 2;
  Volume v = nubisDetail(p);
  Image a = volumeAtlas(v);
  EXPECT_EQ(a.width, 4 * 16);  // 16 slices: a 4 x 4 grid
  EXPECT_EQ(a.height, 4 * 16);
  EXPECT_EQ(std::get<std::string>(a.attributes["atlas_grid"]), "4 4");
  for (int z : {0, 5, 15}) EXPECT_EQ(a.at((z % 4) * 16 + 3, (z / 4) * 16 + 7, 2), v.at(3, 7, z, 2));
}

TEST(CloudVolume, BakesMultiPartExrsWithVolumeAttributes) {
  test::TempDir dir;
  ConfigDocument doc = loadConfigString(
      "seed: 3\nbake:\n  clouds:\n    generator: cloud_volume\n    shape_size: 16\n    shape_cells: 2\n    detail_size: 8\n"
      "    detail_cells: 2\n    curl_size: 16\n",
      "scene.yaml");
  BakeScene scene = readBakeScene(doc);
  const AssetRequest& req = scene.assets[0];
  StoreEntry e = fetchAsset(AssetStore(dir.path()), *req.generator, req.recipe, {}, false);
  ASSERT_EQ(e.files.size(), 5u);
  std::vector<io::ExrPart> parts = io::readExrParts(e.files[0].path);
  ASSERT_EQ(parts.size(), 16u);
  EXPECT_EQ(parts[7].name, "slice_007");
  EXPECT_EQ(std::get<std::string>(parts[7].image.attributes["volume_size"]), "16 16 16");
  EXPECT_EQ(std::get<int>(parts[7].image.attributes["slice"]), 7);
  EXPECT_THAT(std::get<std::string>(parts[0].image.attributes["channels"]), HasSubstr("Perlin-Worley"));
  std::vector<io::ExrPartInfo> info = io::inspectExr(e.files[0].path);
  EXPECT_EQ(info[0].channels[0], "A half");
}

std::string errorOf(const std::string& body) {
  try {
    readBakeScene(loadConfigString("bake:\n  clouds:\n    generator: cloud_volume\n" + body, "scene.yaml"));
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kUsage);
    return e.what();
  }
  return "no error";
}

TEST(CloudVolume, BadParametersAreConfigErrors) {
  EXPECT_THAT(errorOf("    method: report\n    size: 64\n    cells: 12\n"), HasSubstr("bake.clouds.cells: 12 cells do not divide size 64"));
  EXPECT_THAT(errorOf("    method: report\n    size: 64\n    cells: 8\n    layers: 5\n"), HasSubstr("8 cells cannot be halved 4 times"));
  EXPECT_THAT(errorOf("    method: report\n    layers: 0\n"), HasSubstr("bake.clouds.layers: expected an integer in 1..8, got 0"));
  EXPECT_THAT(errorOf("    size: 64\n"), HasSubstr("bake.clouds.size: applies only to method report"));
  EXPECT_THAT(errorOf("    shape_size: 0\n"), HasSubstr("expected an integer in 8..256, got 0"));
  EXPECT_THAT(errorOf("    shape_size: 100\n    shape_cells: 8\n"), HasSubstr("8 cells do not divide shape_size 100"));
  EXPECT_THAT(errorOf("    precision: uint8\n"), HasSubstr("expected one of half, float"));
}

}  // namespace
}  // namespace dusk::gen
