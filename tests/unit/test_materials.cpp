// sky_gradient, terrain_materials, grass_blades, water_normals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "dusk/bake/scene.h"
#include "dusk/bake/scheduler.h"
#include "dusk/gen/materials.h"
#include "dusk/gen/sky_gradient.h"
#include "dusk/io/exr_io.h"
#include "dusk/store/store.h"
#include "test_support.h"

namespace dusk::gen {

using namespace dusk::bake;
using namespace dusk::store;
using namespace dusk::io;
namespace {

using ::testing::HasSubstr;

// Mean |difference| across the wrap-around of channel c against the one across the middle line,
// which is a lattice line of every octave too (even cell counts), so both sit at the same phase.
double wrapRatio(const Image& img, size_t c, bool along_x) {
  double middle = 0, wrap = 0;
  const int n = along_x ? img.width : img.height, m = along_x ? img.height : img.width;
  for (int a = 0; a < m; ++a) {
    auto at = [&](int i) { return along_x ? img.at(i, a, c) : img.at(a, i, c); };
    middle += std::fabs(at(n / 2) - at(n / 2 - 1));
    wrap += std::fabs(at(0) - at(n - 1));
  }
  return wrap / middle;
}

TEST(SkyGradient, DayToNightWithAlphaForTheStars) {
  SkyGradientParams p;
  p.width = 64;
  p.height = 16;
  p.night_alpha = 0.1f;
  Image img = skyGradient(p);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(img.at(0, 0, c), p.day_zenith[c]);  // alpha 1: premultiplied = straight
    EXPECT_FLOAT_EQ(img.at(0, 15, c), p.day_horizon[c]);
    EXPECT_NEAR(img.at(63, 0, c), 0.1f * p.night_zenith[c], 1e-6f);
  }
  EXPECT_FLOAT_EQ(img.at(0, 0, 3), 1.0f);
  EXPECT_FLOAT_EQ(img.at(63, 8, 3), 0.1f);
  for (int x = 1; x < 64; ++x) ASSERT_LE(img.at(x, 5, 3), img.at(x - 1, 5, 3));  // night only comes
  // At sunset the horizon glows in the sunset colour.
  const int mid = 32;
  EXPECT_GT(img.at(mid, 15, 0), img.at(mid, 15, 2));
}

TEST(SkyGradient, SunsetMustLeaveRoomForDayAndNight) {
  try {
    readBakeScene(loadConfigString("bake:\n  sky: {generator: sky_gradient, sunset: 0.9, sunset_width: 0.2}\n", "scene.yaml"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bake.sky.sunset_width: sunset 0.9 ± 0.2 leaves the 0..1 range"));
  }
  try {
    readBakeScene(loadConfigString("bake:\n  sky: {generator: sky_gradient, day_zenith: [0.1, 0.2]}\n", "scene.yaml"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bake.sky.day_zenith: expected a sequence of 3 finite numbers in 0..100, got 2 values"));
  }
  try {
    readBakeScene(loadConfigString("bake:\n  sky: {generator: sky_gradient, day_zenith: [0.1, .nan, 0.3]}\n", "scene.yaml"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bake.sky.day_zenith[1]: expected a finite number"));
  }
}

TEST(TerrainMaterials, LayersTileWithUnitNormalsAndBoundedAlbedo) {
  for (const char* name : {"sand", "grass", "rock", "snow"}) {
    MaterialLayer l{name, {0.5f, 0.4f, 0.3f}, 0.5f, 3.0f, 0.1f, 8.0f};
    Image img = materialLayer(l, 128, 5, 1);
    ASSERT_EQ(img.channels.size(), 6u);
    for (size_t c : {size_t(0), size_t(3), size_t(4)}) {
      EXPECT_NEAR(wrapRatio(img, c, true), 1.0, 0.5) << name << " channel " << c;
      EXPECT_NEAR(wrapRatio(img, c, false), 1.0, 0.5) << name << " channel " << c;
    }
    for (size_t p = 0; p < img.pixelCount(); ++p) {
      const float* px = &img.pixels[p * 6];
      for (int c = 0; c < 3; ++c) ASSERT_TRUE(px[c] >= 0.0f && px[c] <= 1.0f);
      ASSERT_NEAR(std::sqrt(px[3] * px[3] + px[4] * px[4] + px[5] * px[5]), 1.0, 1e-5);
    }
    EXPECT_EQ(materialLayer(l, 128, 5, 2).pixels, img.pixels) << name;  // jobs never change the output
    EXPECT_NE(materialLayer(l, 128, 6, 1).pixels, img.pixels) << name;
  }
}

TEST(TerrainMaterials, BakesOnePartPerLayerWithSpecular) {
  test::TempDir dir;
  BakeScene s = readBakeScene(loadConfigString("bake:\n  m: {generator: terrain_materials, size: 64, rock_shininess: 20}\n", "scene.yaml"));
  StoreEntry e = fetchAsset(AssetStore(dir.path()), *s.assets[0].generator, s.assets[0].recipe, {}, false);
  std::vector<io::ExrPart> parts = io::readExrParts(e.files[0].path);
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[2].name, "rock");
  EXPECT_EQ(std::get<float>(parts[2].image.attributes["shininess"]), 20.0f);
  EXPECT_EQ(std::get<std::string>(parts[3].image.attributes["layer"]), "snow");
  EXPECT_GT(std::get<float>(parts[3].image.attributes["specular_intensity"]), std::get<float>(parts[0].image.attributes["specular_intensity"]));
}

TEST(GrassBlades, PremultipliedCoverageFromTheBottomInEveryVariant) {
  GrassParams p;
  p.width = 256;
  p.height = 128;
  Image img = grassBlades(p);
  for (size_t i = 0; i < img.pixelCount(); ++i) {
    const float a = img.pixels[i * 4 + 3];
    ASSERT_GE(a, 0.0f);
    ASSERT_LE(a, 1.0f);
    for (int c = 0; c < 3; ++c) ASSERT_LE(img.pixels[i * 4 + c], a + 1e-6f);
  }
  const int column = p.width / p.variants;
  for (int v = 0; v < p.variants; ++v) {
    float bottom = 0;
    for (int x = v * column; x < (v + 1) * column; ++x) bottom = std::max(bottom, img.at(x, p.height - 1, 3));
    EXPECT_GT(bottom, 0.9f) << "variant " << v;
  }
  float top = 0;
  for (int x = 0; x < p.width; ++x) top = std::max(top, img.at(x, 0, 3));
  EXPECT_LT(top, 0.5f);  // blades are shorter than the texture
  GrassParams q = p;
  q.seed = 2;
  EXPECT_NE(grassBlades(q).pixels, img.pixels);
  EXPECT_EQ(grassBlades(p).pixels, img.pixels);
}

TEST(WaterNormals, TilesInSpaceAndTimeWithUnitNormals) {
  WaterParams p;
  p.size = 32;
  p.frames = 16;
  p.strength = 2.0f;
  std::vector<Image> f = waterNormals(p);
  ASSERT_EQ(f.size(), 16u);
  EXPECT_NEAR(wrapRatio(f[3], 0, true), 1.0, 0.5);
  EXPECT_NEAR(wrapRatio(f[3], 1, false), 1.0, 0.5);
  // Time: the last frame leads into the first like any two neighbouring frames.
  auto frameDiff = [&](const Image& a, const Image& b) {
    double d = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) d += std::fabs(a.pixels[i] - b.pixels[i]);
    return d;
  };
  double interior = 0;
  for (int t = 1; t < 16; ++t) interior += frameDiff(f[t], f[t - 1]);
  interior /= 15;
  EXPECT_NEAR(frameDiff(f[0], f[15]) / interior, 1.0, 0.5);
  for (size_t i = 0; i < f[0].pixels.size(); i += 3) {
    ASSERT_NEAR(std::sqrt(f[0].pixels[i] * f[0].pixels[i] + f[0].pixels[i + 1] * f[0].pixels[i + 1] + f[0].pixels[i + 2] * f[0].pixels[i + 2]), 1.0, 1e-5);
  }
  WaterParams two = p;
  two.jobs = 2;
  EXPECT_EQ(waterNormals(two)[7].pixels, f[7].pixels);
}

}  // namespace
}  // namespace dusk::gen
