// Timeline, camera path and wind model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dusk/error.h"
#include "dusk/light/sun.h"
#include "dusk/sequence/animation.h"

namespace dusk::sequence {

using namespace dusk::light;
namespace {

TEST(Timeline, DayModeSpansStartToEnd) {
  Timeline t = Timeline::day(5.0, 21.0, 49);
  EXPECT_EQ(t.frames(), 49);
  EXPECT_DOUBLE_EQ(t.at(0).hours, 5.0);
  EXPECT_DOUBLE_EQ(t.at(24).hours, 13.0);
  EXPECT_DOUBLE_EQ(t.at(48).hours, 21.0);
  EXPECT_FALSE(t.at(3).utc_seconds);
  EXPECT_DOUBLE_EQ(Timeline::day(7.5, 9.0, 1).at(0).hours, 7.5);
}

TEST(Timeline, FractionalFramesLieBetweenTheirNeighbours) {
  Timeline day = Timeline::day(6.0, 8.0, 5);  // 30 minutes a frame
  EXPECT_DOUBLE_EQ(day.at(2.5).hours, 7.25);
  EXPECT_DOUBLE_EQ(day.at(2.5).seconds, 4500.0);
  EXPECT_DOUBLE_EQ(day.frameSeconds(), 1800.0);
  EXPECT_EQ(Timeline::day(6.0, 6.0, 1).frameSeconds(), 0.0);
  Timeline utc = Timeline::utc("2026-06-21T03:30:00Z", "2026-06-21T04:30:00Z", 600, "timeline");
  EXPECT_DOUBLE_EQ(*utc.at(1.25).utc_seconds - *utc.at(1).utc_seconds, 150.0);
  EXPECT_DOUBLE_EQ(utc.frameSeconds(), 600.0);
  EXPECT_EQ(formatUtc(*utc.at(1.25).utc_seconds), "2026-06-21T03:42:30Z");
}

TEST(Timeline, UtcModeStepsInstants) {
  Timeline t = Timeline::utc("2026-06-21T03:30:00Z", "2026-06-21T04:30:00Z", 600, "timeline");
  EXPECT_EQ(t.frames(), 7);
  EXPECT_EQ(formatUtc(*t.at(6).utc_seconds), "2026-06-21T04:30:00Z");
  EXPECT_DOUBLE_EQ(t.at(1).hours, 3.0 + 40.0 / 60.0);
  EXPECT_DOUBLE_EQ(t.at(3).seconds, 1800.0);
  EXPECT_DOUBLE_EQ(Timeline::day(6.0, 8.0, 5).at(2).seconds, 3600.0);
  EXPECT_EQ(*parseUtc("1970-01-02T00:00:00Z"), 86400);
  EXPECT_FALSE(parseUtc("2026-02-30T00:00:00Z"));
  EXPECT_FALSE(parseUtc("2026-06-21 03:30"));
  EXPECT_THROW(Timeline::utc("2026-06-21T05:00:00Z", "2026-06-21T04:00:00Z", 60, "timeline"), Error);
  EXPECT_THROW(Timeline::utc("2026-06-21T03:00:00Z", "2026-06-21T04:00:00Z", 0, "timeline"), Error);
}

TEST(Sun, SpaModeIsTheSolarPosition) {
  // The SPA report's example instant; the renderer's sun is that position, lit by elevation.
  SunSettings s;
  s.model = SunSettings::Model::kSpa;
  s.observer.latitude_deg = 39.742476;
  s.observer.longitude_deg = -105.1786;
  s.observer.elevation_m = 1830.14;
  s.observer.pressure_mbar = 820;
  s.observer.temperature_c = 11;
  s.delta_t = 67.0;
  TimeOfDay t;
  t.utc_seconds = *parseUtc("2003-10-17T19:30:30Z");
  const Sun sun = sunAt(s, t);
  EXPECT_NEAR(sun.elevation_deg, 39.888378, 1e-5);
  EXPECT_NEAR(sun.azimuth_deg, 194.340241, 1e-5);
  // Azimuth 194° (south-south-west): north = -Z, east = +X, so +Z and a little -X.
  EXPECT_GT(sun.direction.z, 0.0);
  EXPECT_LT(sun.direction.x, 0.0);
  EXPECT_NEAR(glm::length(sun.direction), 1.0, 1e-12);
  EXPECT_THROW(sunAt(s, TimeOfDay{}), Error);
  // Low sun: warmer (less blue) than a high one; night: no direct light.
  const Sun low = sunFromAngles(3.0, 90.0, s.light), high = sunFromAngles(60.0, 90.0, s.light), night = sunFromAngles(-10.0, 0.0, s.light);
  EXPECT_LT(low.color.b / low.color.r, high.color.b / high.color.r);
  EXPECT_EQ(night.color, glm::dvec3(0.0));
}

TEST(CameraPath, InterpolatesThroughKeyframes) {
  std::vector<CameraKey> keys = {{0, {0, 10, 0}, lookAt({0, 10, 0}, {0, 0, -100}), 50},
                                 {1, {10, 12, 0}, lookAt({10, 12, 0}, {0, 0, -100}), 40},
                                 {3, {20, 10, 5}, lookAt({20, 10, 5}, {100, 0, 0}), 30}};
  CameraPath path(keys);
  for (const CameraKey& k : keys) {
    CameraPose p = path.at(k.time);
    EXPECT_NEAR(glm::distance(p.position, k.position), 0.0, 1e-12);
    EXPECT_NEAR(std::fabs(glm::dot(p.orientation, k.orientation)), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(p.fov_deg, k.fov_deg);
  }
  EXPECT_DOUBLE_EQ(path.at(0.5).fov_deg, 45.0);
  // Catmull-Rom is C1 in its parameter: at a keyframe the direction of motion does not jump (the
  // speed scales with the neighbouring segments' durations, 1 s and 2 s here).
  const double h = 1e-6;
  glm::dvec3 before = (path.at(1.0).position - path.at(1.0 - h).position) / h;
  glm::dvec3 after = (path.at(1.0 + h).position - path.at(1.0).position) / h;
  EXPECT_NEAR(glm::dot(glm::normalize(before), glm::normalize(after)), 1.0, 1e-4);
  EXPECT_NEAR(glm::length(before) / glm::length(after), 2.0, 1e-3);
  EXPECT_EQ(path.at(-5).position, keys[0].position);  // holds before and after
  EXPECT_EQ(path.at(9).position, keys[2].position);
  glm::dquat q = path.at(2.0).orientation;
  EXPECT_NEAR(glm::length(q), 1.0, 1e-12);
  // lookAt: the camera's -Z points at the target.
  glm::dvec3 forward = lookAt({0, 0, 0}, {3, 0, 4}) * glm::dvec3(0, 0, -1);
  EXPECT_NEAR(forward.x, 0.6, 1e-12);
  EXPECT_NEAR(forward.z, 0.8, 1e-12);
}

TEST(CameraPath, InvalidPaths) {
  EXPECT_THROW(CameraPath({{0, {0, 0, 0}, {1, 0, 0, 0}, 50}}), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CameraPath({{0, {0, 0, 0}, {1, 0, 0, 0}, 50}, {1, {nan, 0, 0}, {1, 0, 0, 0}, 50}}), std::invalid_argument);
  EXPECT_THROW(CameraPath({{1, {0, 0, 0}, {1, 0, 0, 0}, 50}, {1, {1, 0, 0}, {1, 0, 0, 0}, 50}}), std::invalid_argument);
  EXPECT_THROW(CameraPath({{0, {0, 0, 0}, {0, 0, 0, 0}, 50}, {1, {1, 0, 0}, {1, 0, 0, 0}, 50}}), std::invalid_argument);
  EXPECT_THROW(CameraPath({{0, {0, 0, 0}, {1, 0, 0, 0}, 200}, {1, {1, 0, 0}, {1, 0, 0, 0}, 50}}), std::invalid_argument);
}

TEST(Wind, BrownianDirectionIsDeterministicAndContinuous) {
  WindParams p;
  p.seed = 4;
  WindState a = windAt(p, 125.0), b = windAt(p, 125.0);
  EXPECT_EQ(a.angle_deg, b.angle_deg);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_DOUBLE_EQ(windAt(p, 0.0).angle_deg, p.start_angle);
  // Linear between changes: the midpoint of a period is the mean of its ends.
  const double s = windAt(p, 120.0).angle_deg, e = windAt(p, 180.0).angle_deg;
  EXPECT_NEAR(windAt(p, 150.0).angle_deg, 0.5 * (s + e), 1e-9);
  // Changes are normally distributed with the given spread.
  double sum = 0, sum_sq = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double d = windAt(p, (k + 1) * p.period).angle_deg - windAt(p, k * p.period).angle_deg;
    sum += d;
    sum_sq += d * d;
  }
  EXPECT_NEAR(sum / n, 0.0, 3.0);
  EXPECT_NEAR(std::sqrt(sum_sq / n), p.spread, 2.5);
  WindParams other = p;
  other.seed = 5;
  EXPECT_NE(windAt(other, 300.0).angle_deg, windAt(p, 300.0).angle_deg);
  // The offset moves at the wind speed.
  EXPECT_NEAR(glm::length(windAt(p, 1.0).offset), p.speed, 1e-9);
  EXPECT_NEAR(glm::length(windAt(p, 0.5).direction), 1.0, 1e-12);
}

}  // namespace
}  // namespace dusk::sequence
