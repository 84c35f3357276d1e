// The star_field generator: the dome image's stars lie in the circle, the star map's magnitudes
// follow the documented distribution, and the output is a deterministic function of the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dusk/gen/star_field.h"

namespace dusk::gen {

namespace {

TEST(StarField, DomeStarsLieInTheCircleWithTheirShades) {
  StarFieldParams p;
  p.size = 256;
  p.count = 2000;
  p.radius = 0.6;
  p.shade_min = 0.3;
  p.shade_max = 0.8;
  Image img = starDome(p);
  ASSERT_EQ(img.width, 256);
  ASSERT_EQ(img.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  size_t lit = 0;
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      float v = img.at(x, y, 0);
      if (v == 0.0f) continue;
      ++lit;
      EXPECT_EQ(img.at(x, y, 3), v);
      EXPECT_GE(v, 0.3f);
      EXPECT_LE(v, 0.8f);
      double dx = x + 0.5 - 128, dy = y + 0.5 - 128;
      EXPECT_LE(std::sqrt(dx * dx + dy * dy), 0.6 * 128 + 1.5) << x << "," << y;
    }
  }
  // Some stars share a texel (2000 in about 18000 texels): most remain separate.
  EXPECT_GT(lit, 1800u);
  EXPECT_LE(lit, 2000u);
}

TEST(StarField, DeterministicPerSeed) {
  StarFieldParams p;
  p.size = 64;
  p.count = 100;
  p.equirect_width = 128;
  p.equirect_stars = 300;
  EXPECT_EQ(starDome(p).pixels, starDome(p).pixels);
  EXPECT_EQ(starEquirect(p).pixels, starEquirect(p).pixels);
  StarFieldParams q = p;
  q.seed = 2;
  EXPECT_NE(starDome(p).pixels, starDome(q).pixels);
  EXPECT_NE(starEquirect(p).pixels, starEquirect(q).pixels);
}

TEST(StarField, MagnitudesFollowTheCountLaw) {
  StarFieldParams p;
  p.equirect_width = 2048;
  p.equirect_stars = 20000;
  Image img = starEquirect(p);
  const int w = img.width, h = img.height;
  ASSERT_EQ(h, 1024);
  const double texel = (2 * std::numbers::pi / w) * (std::numbers::pi / h);
  size_t stars = 0, brighter_55 = 0, brighter_45 = 0;
  double faintest = -100, brightest = 100;
  for (int y = 0; y < h; ++y) {
    double omega = texel * std::sin((y + 0.5) * std::numbers::pi / h);
    for (int x = 0; x < w; ++x) {
      float L = img.at(x, y, 0);
      if (L <= 0) continue;
      ++stars;
      double m = -2.5 * std::log10(L * omega / 2.54e-6);
      faintest = std::max(faintest, m);
      brightest = std::min(brightest, m);
      brighter_55 += m < 5.5;
      brighter_45 += m < 4.5;
    }
  }
  EXPECT_GT(stars, 19800u);  // a handful of texels hold two stars
  EXPECT_LE(faintest, 6.5 + 1e-3);
  EXPECT_GE(brightest, -1.5 - 1e-3);
  // N(<m) ∝ 10^(0.47 m): one magnitude brighter, 10^-0.47 = 0.339 times as many stars.
  EXPECT_NEAR(static_cast<double>(brighter_55) / stars, std::pow(10.0, -0.47), 0.02);
  EXPECT_NEAR(static_cast<double>(brighter_45) / brighter_55, std::pow(10.0, -0.47), 0.04);
  // Uniform on the sphere: as many stars north as south of the equator.
  size_t north = 0;
  for (int y = 0; y < h / 2; ++y) {
    for (int x = 0; x < w; ++x) north += img.at(x, y, 0) > 0;
  }
  EXPECT_NEAR(static_cast<double>(north) / stars, 0.5, 0.02);
}

}  // namespace
}  // namespace dusk::gen
