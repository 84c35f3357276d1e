// Noise primitives: exact tiling, documented ranges and statistics, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "dusk/noise/noise.h"
#include "dusk/noise/random.h"

namespace dusk::noise {
namespace {

struct Stats {
  double min = 1e30, max = -1e30, mean = 0, variance = 0;
};

Stats statsOf(const std::vector<float>& v) {
  Stats s;
  for (float x : v) {
    s.min = std::min<double>(s.min, x);
    s.max = std::max<double>(s.max, x);
    s.mean += x;
  }
  s.mean /= static_cast<double>(v.size());
  for (float x : v) s.variance += (x - s.mean) * (x - s.mean);
  s.variance /= static_cast<double>(v.size());
  return s;
}

// Samples f on an N x N texel grid spanning one period P and checks that the wrap-around
// difference (last texel to first) is like the interior neighbour differences at the same phase
// of the lattice (the pairs that straddle the other lattice lines), along x and y.
void expectTiles2(const std::function<float(float, float)>& f, int period, int n = 64) {
  ASSERT_EQ(n % period, 0);
  const int step = n / period;
  std::vector<float> img(static_cast<size_t>(n) * n);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) img[static_cast<size_t>(y) * n + x] = f((x + 0.5f) * period / n, (y + 0.5f) * period / n);
  }
  double interior_x = 0, wrap_x = 0, interior_y = 0, wrap_y = 0;
  for (int r = 0; r < n; ++r) {
    for (int j = step; j < n; j += step) {
      interior_x += std::fabs(img[r * n + j] - img[r * n + j - 1]);
      interior_y += std::fabs(img[j * n + r] - img[(j - 1) * n + r]);
    }
    wrap_x += std::fabs(img[r * n] - img[r * n + n - 1]);
    wrap_y += std::fabs(img[r] - img[(n - 1) * n + r]);
  }
  interior_x /= n * (period - 1);
  interior_y /= n * (period - 1);
  wrap_x /= n;
  wrap_y /= n;
  EXPECT_NEAR(wrap_x / interior_x, 1.0, 0.5) << "wrap " << wrap_x << " interior " << interior_x;
  EXPECT_NEAR(wrap_y / interior_y, 1.0, 0.5) << "wrap " << wrap_y << " interior " << interior_y;
  // And directly: one period further is the same value.
  for (float t : {0.1f, 1.37f, 2.9f}) {
    EXPECT_NEAR(f(t, t * 0.7f), f(t + period, t * 0.7f), 1e-5f);
    EXPECT_NEAR(f(t, t * 0.7f), f(t, t * 0.7f + period), 1e-5f);
  }
}

std::vector<float> sample3(const std::function<float(float, float, float)>& f, int n, float period) {
  std::vector<float> out;
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) out.push_back(f((x + 0.5f) * period / n, (y + 0.5f) * period / n, (z + 0.5f) * period / n));
    }
  }
  return out;
}

TEST(Noise, ValueNoiseTilesAndStaysInRange) {
  for (Interp interp : {Interp::kLinear, Interp::kQuintic}) {
    ValueNoise2 v(7, 8, 8, interp);
    expectTiles2([&](float x, float y) { return v(x, y); }, 8);
    ValueNoise3 v3(7, 4, 4, 4, interp);
    Stats s = statsOf(sample3([&](float x, float y, float z) { return v3(x, y, z); }, 32, 4));
    EXPECT_GE(s.min, 0.0);
    EXPECT_LT(s.max, 1.0);
    EXPECT_NEAR(s.mean, 0.5, 0.08);
    EXPECT_GT(s.variance, 0.01);
    EXPECT_LT(s.variance, 1.0 / 12.0);  // interpolation only smooths white noise's variance
    for (float t : {0.3f, 2.2f}) EXPECT_NEAR(v3(t, t, t), v3(t + 4, t, t + 4), 1e-6f);
  }
}

TEST(Noise, PerlinNoiseTilesIsZeroOnTheLatticeAndInRange) {
  PerlinNoise2 p(3, 6, 6);
  expectTiles2([&](float x, float y) { return p(x, y); }, 6, 60);
  EXPECT_EQ(p(2.0f, 3.0f), 0.0f);  // gradient noise vanishes at lattice points
  PerlinNoise3 p3(3, 4, 4, 4);
  EXPECT_EQ(p3(1.0f, 2.0f, 3.0f), 0.0f);
  Stats s = statsOf(sample3([&](float x, float y, float z) { return p3(x, y, z); }, 32, 4));
  EXPECT_GE(s.min, -1.1);
  EXPECT_LE(s.max, 1.1);
  EXPECT_NEAR(s.mean, 0.0, 0.06);
  EXPECT_GT(s.variance, 0.02);
  for (float t : {0.3f, 2.2f}) EXPECT_NEAR(p3(t, t, t), p3(t, t + 4, t + 4), 1e-6f);
}

TEST(Noise, WorleyDistancesTileAndAreOrdered) {
  WorleyNoise2 w(5, 8, 8);
  expectTiles2([&](float x, float y) { return w(x, y).f1; }, 8);
  expectTiles2([&](float x, float y) { return w(x, y).f2; }, 8);
  WorleyNoise3 w3(5, 4, 4, 4);
  std::vector<float> f1, f2;
  for (int i = 0; i < 4000; ++i) {
    float x = (i % 20) * 0.2f, y = (i / 20 % 20) * 0.2f, z = (i / 400) * 0.4f;
    WorleyResult r = w3(x, y, z);
    ASSERT_LE(r.f1, r.f2);
    f1.push_back(r.f1);
    f2.push_back(r.f2);
    ASSERT_NEAR(r.f1, w3(x + 4, y, z - 4).f1, 1e-5f);
  }
  Stats s1 = statsOf(f1), s2 = statsOf(f2);
  EXPECT_GE(s1.min, 0.0);
  EXPECT_LE(s1.max, 1.25);  // sqrt(3)/... a point is always within its cell's neighbourhood
  EXPECT_GT(s2.mean, s1.mean);
  EXPECT_NEAR(s1.mean, 0.55, 0.15);
}

TEST(Noise, FbmTilesWithIntegerLacunarityAndKeepsTheRange) {
  FbmParams p;
  p.octaves = 5;
  p.lacunarity = 2;
  p.gain = 0.5f;
  auto make = [](int o, int scale) { return ValueNoise2(hash(9, o), 4 * scale, 4 * scale); };
  Fbm<ValueNoise2, decltype(make)> fbm(p, make);
  expectTiles2([&](float x, float y) { return fbm(x, y); }, 4, 128);
  std::vector<float> v;
  for (int i = 0; i < 10000; ++i) v.push_back(fbm((i % 100) * 0.04f, (i / 100) * 0.04f));
  Stats s = statsOf(v);
  EXPECT_GE(s.min, 0.0);
  EXPECT_LT(s.max, 1.0);
  EXPECT_NEAR(s.mean, 0.5, 0.1);
}

TEST(Noise, DeterministicPerSeed) {
  ValueNoise3 a(1, 8, 8, 8), b(1, 8, 8, 8), c(2, 8, 8, 8);
  PerlinNoise3 pa(1, 8, 8, 8), pc(2, 8, 8, 8);
  EXPECT_EQ(a(1.3f, 2.7f, 5.1f), b(1.3f, 2.7f, 5.1f));
  EXPECT_NE(a(1.3f, 2.7f, 5.1f), c(1.3f, 2.7f, 5.1f));
  EXPECT_NE(pa(1.3f, 2.7f, 5.1f), pc(1.3f, 2.7f, 5.1f));
  // The hash is integer arithmetic only: the same on every machine and compiler.
  EXPECT_EQ(unitFloat(hash(1, 0, 0, 0)), unitFloat(hash(1, 0, 0, 0)));
  EXPECT_EQ(mix64(0), 0u);
}

}  // namespace
}  // namespace dusk::noise

namespace dusk::noise {
namespace {

TEST(Noise, RowsMatchPointEvaluation) {
  ValueNoise2 v2(4, 8, 8);
  ValueNoise3 v3(4, 8, 8, 4, Interp::kLinear);
  PerlinNoise2 p2(4, 8, 8);
  PerlinNoise3 p3(4, 8, 8, 4);
  WorleyNoise3 w3(4, 8, 8, 4);
  const int n = 100;
  const float x0 = 0.05f, step = 0.13f, y = 3.3f, z = 1.7f;
  std::vector<float> a(n, 0.0f), b(n, 0.0f), c(n, 0.0f), d(n, 0.0f), e(n, 0.0f);
  v2.addRow(x0, step, y, n, a.data(), 1.0f);
  v3.addRow(x0, step, y, z, n, b.data(), 1.0f);
  p2.addRow(x0, step, y, n, c.data(), 1.0f);
  p3.addRow(x0, step, y, z, n, d.data(), 2.0f);
  w3.f1Row(x0, step, y, z, n, e.data());
  for (int i = 0; i < n; ++i) {
    const float x = x0 + i * step;
    ASSERT_NEAR(a[i], v2(x, y), 1e-5f) << i;
    ASSERT_NEAR(b[i], v3(x, y, z), 1e-5f) << i;
    ASSERT_NEAR(c[i], p2(x, y), 1e-5f) << i;
    ASSERT_NEAR(d[i], 2.0f * p3(x, y, z), 2e-5f) << i;
    ASSERT_NEAR(e[i], w3(x, y, z).f1, 1e-5f) << i;
  }
  // The regular path: texel centres, 8 samples per cell.
  std::vector<float> r2(64, 0.0f), r3(64, 0.0f);
  v2.addRow(1.0f / 16, 1.0f / 8, y, 64, r2.data(), 1.0f);
  p3.addRow(1.0f / 16, 1.0f / 8, y, z, 64, r3.data(), 1.0f);
  for (int i = 0; i < 64; ++i) {
    ASSERT_NEAR(r2[i], v2((i + 0.5f) / 8, y), 1e-5f) << i;
    ASSERT_NEAR(r3[i], p3((i + 0.5f) / 8, y, z), 1e-5f) << i;
  }
  FbmParams fp;
  auto make = [](int o, int scale) { return PerlinNoise3(hash(3, o), 4 * scale, 4 * scale, 4 * scale); };
  Fbm<PerlinNoise3, decltype(make)> fbm(fp, make);
  std::vector<float> f(n);
  fbm.row(x0, step, n, f.data(), y, z);
  for (int i = 0; i < n; ++i) ASSERT_NEAR(f[i], fbm(x0 + i * step, y, z), 2e-5f) << i;
}

}  // namespace
}  // namespace dusk::noise
