// Frame samples for exact motion blur and depth of field (render/sequence/samples.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "dusk/sequence/samples.h"

namespace dusk::sequence {
namespace {

TEST(FrameSamples, OneSampleIsThePinholeAtTheFrame) {
  ShutterSettings shutter{0.5, ShutterSettings::Position::kCenter};
  LensSettings lens;
  lens.f_stop = 2.8;
  const auto one = frameSamples(1, shutter, lens);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].time, 0.0);
  EXPECT_EQ(one[0].lens, glm::dvec2(0.0));
  EXPECT_EQ(one[0].pixel, glm::dvec2(0.0));
  // Sample 0 of any count is that one too (the AOVs' sample).
  const auto many = frameSamples(16, shutter, lens);
  EXPECT_EQ(many[0].time, 0.0);
  EXPECT_EQ(many[0].lens, glm::dvec2(0.0));
  EXPECT_EQ(many[0].pixel, glm::dvec2(0.0));
}

TEST(FrameSamples, TimesAreStratifiedInsideTheShutter) {
  for (auto [position, lo] : {std::pair{ShutterSettings::Position::kStart, 0.0}, std::pair{ShutterSettings::Position::kCenter, -0.25},
                              std::pair{ShutterSettings::Position::kEnd, -0.5}}) {
    for (int n : {2, 3, 8, 64}) {
      const auto s = frameSamples(n, ShutterSettings{0.5, position}, LensSettings{});
      std::vector<int> strata(static_cast<size_t>(n), 0);
      for (const FrameSample& x : s) {
        ASSERT_GE(x.time, lo - 1e-12);
        ASSERT_LT(x.time, lo + 0.5);
        strata[static_cast<size_t>(std::floor((x.time - lo) / 0.5 * n + 1e-9))]++;
      }
      for (int c : strata) EXPECT_EQ(c, 1) << "n " << n;  // one sample per stratum
    }
  }
  // A 180° shutter is half a frame; without motion blur every time is the frame's.
  for (const FrameSample& x : frameSamples(8, ShutterSettings{}, LensSettings{})) EXPECT_EQ(x.time, 0.0);
}

TEST(FrameSamples, LensPointsCoverTheApertureEvenly) {
  LensSettings lens;
  lens.f_stop = 2;
  const auto s = frameSamples(256, ShutterSettings{}, lens);
  int quadrants[4] = {}, inner = 0;
  for (const FrameSample& x : s) {
    ASSERT_LE(glm::length(x.lens), 1.0 + 1e-12);
    ASSERT_GE(x.pixel.x, -0.5);
    ASSERT_LT(x.pixel.x, 0.5);
    quadrants[(x.lens.x >= 0) + 2 * (x.lens.y >= 0)]++;
    inner += glm::length(x.lens) < std::sqrt(0.5);  // half the disc's area
  }
  for (int q : quadrants) EXPECT_NEAR(q, 64, 6);
  EXPECT_NEAR(inner, 128, 8);
  // Without an f-stop the lens stays at the pinhole.
  for (const FrameSample& x : frameSamples(8, ShutterSettings{}, LensSettings{})) EXPECT_EQ(x.lens, glm::dvec2(0.0));
}

TEST(Aperture, PolygonPointsStayInsideThePolygon) {
  for (int blades : {3, 5, 6, 9}) {
    const double apothem = std::cos(3.14159265358979 / blades);
    for (int i = 0; i < 500; ++i) {
      const glm::dvec2 p = polygonAperture((i + 0.5) / 500.0, radicalInverse(i, 3), blades, 10.0);
      // Inside every edge's half-plane: the projection on each edge normal is at most the apothem.
      for (int k = 0; k < blades; ++k) {
        const double a = (10.0 + (k + 0.5) * 360.0 / blades) * 3.14159265358979 / 180.0;
        ASSERT_LE(p.x * std::cos(a) + p.y * std::sin(a), apothem + 1e-9) << blades << " blades";
      }
    }
  }
  EXPECT_EQ(concentricDisc(0.5, 0.5), glm::dvec2(0.0));
  EXPECT_NEAR(glm::length(concentricDisc(1.0, 0.5)), 1.0, 1e-12);
}

TEST(ThinLens, FocalLengthAndAperture) {
  // A 36 mm sensor with a 50 mm lens sees 39.6° horizontally; at 16:9 that is 22.9° vertically.
  const double vfov = 2 * std::atan(std::tan(0.5 * 2 * std::atan(18.0 / 50.0)) / (16.0 / 9.0)) * 180.0 / 3.14159265358979;
  EXPECT_NEAR(focalLengthMm(vfov, 16.0 / 9.0, 36.0), 50.0, 1e-9);
  EXPECT_NEAR(apertureRadius(50.0, 2.0), 0.0125, 1e-12);  // 25 mm across
  EXPECT_EQ(apertureRadius(50.0, 0.0), 0.0);
}

TEST(ThinLens, TheFocusPlaneStaysAndOthersMove) {
  const glm::dmat4 view = glm::lookAt(glm::dvec3(0, 2, 10), glm::dvec3(0, 2, 0), glm::dvec3(0, 1, 0));
  const glm::dmat4 proj = glm::perspective(glm::radians(40.0), 1.5, 0.5, 1000.0);
  glm::dmat4 v, p;
  lensView(view, proj, glm::dvec2(0.02, -0.01), 6.0, v, p);
  auto ndc = [](const glm::dmat4& m, const glm::dvec3& x) {
    const glm::dvec4 c = m * glm::dvec4(x, 1.0);
    return glm::dvec2(c) / c.w;
  };
  const glm::dvec3 focused(0.7, 2.4, 4.0), near_point(0.3, 2.1, 8.0), far_point(-1.0, 3.0, -20.0);  // 6 m, 2 m, 30 m away
  const glm::dvec2 a = ndc(proj * view, focused), b = ndc(p * v, focused);
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_GT(glm::length(ndc(proj * view, near_point) - ndc(p * v, near_point)), 1e-3);
  EXPECT_GT(glm::length(ndc(proj * view, far_point) - ndc(p * v, far_point)), 1e-4);
}

}  // namespace
}  // namespace dusk::sequence
