// Frame samples for exact motion blur and depth of field; see samples.h. P. Shirley, K. Chiu, "A
// Low Distortion Map Between Disk and Square" (1997); P. Haeberli, K. Akeley, "The Accumulation
// Buffer: Hardware Support for High-Quality Rendering" (SIGGRAPH 1990).
#include "dusk/sequence/samples.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace dusk::sequence {

namespace {

constexpr double kPi = 3.14159265358979323846;

double frac(double x) { return x - std::floor(x); }

}  // namespace

double radicalInverse(int i, int base) {
  double f = 1, r = 0;
  for (; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

glm::dvec2 concentricDisc(double u, double v) {
  const double a = 2 * u - 1, b = 2 * v - 1;
  if (a == 0 && b == 0) return {0, 0};
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = kPi / 4 * (b / a);
  } else {
    r = b;
    phi = kPi / 2 - kPi / 4 * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

glm::dvec2 polygonAperture(double u, double v, int blades, double rotation_deg) {
  // Pick a triangle (centre, corner k, corner k + 1) by u, then a uniform point in it: the square
  // root of one coordinate for the radial spread, the other along the edge.
  const double scaled = u * blades;
  const int k = std::min(blades - 1, static_cast<int>(scaled));
  const double along = scaled - k;
  const double rot = rotation_deg * kPi / 180.0;
  const double a0 = rot + 2 * kPi * k / blades, a1 = rot + 2 * kPi * (k + 1) / blades;
  const glm::dvec2 c0(std::cos(a0), std::sin(a0)), c1(std::cos(a1), std::sin(a1));
  const double radial = std::sqrt(v);
  return radial * ((1 - along) * c0 + along * c1);
}

std::vector<FrameSample> frameSamples(int samples, const ShutterSettings& shutter, const LensSettings& lens) {
  const int n = std::max(samples, 1);
  double start = 0;  // of the shutter interval, in frames relative to the frame
  switch (shutter.position) {
    case ShutterSettings::Position::kStart: start = 0; break;
    case ShutterSettings::Position::kCenter: start = -0.5 * shutter.shutter; break;
    case ShutterSettings::Position::kEnd: start = -shutter.shutter; break;
  }
  std::vector<FrameSample> out(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    FrameSample& s = out[static_cast<size_t>(k)];
    s.time = start + shutter.shutter * frac(0.5 + static_cast<double>(k) / n);
    // Roberts' R2 sequence (the plastic number's generalised golden ratio): low discrepancy for
    // every N, and unrelated to the pixel's Halton points.
    const double u = frac(0.5 + k * 0.7548776662466927), v = frac(0.5 + k * 0.5698402909980532);
    if (lens.f_stop > 0) s.lens = lens.blades >= 3 ? polygonAperture(u, v, lens.blades, lens.rotation_deg) : concentricDisc(u, v);
    s.pixel = glm::dvec2(frac(radicalInverse(k, 2) + 0.5) - 0.5, frac(radicalInverse(k, 3) + 0.5) - 0.5);
  }
  return out;
}

double focalLengthMm(double vfov_deg, double aspect, double sensor_width_mm) {
  const double hfov = 2 * std::atan(std::tan(vfov_deg * kPi / 360.0) * aspect);
  return 0.5 * sensor_width_mm / std::tan(0.5 * hfov);
}

double apertureRadius(double focal_mm, double f_stop) { return f_stop > 0 ? 0.5 * focal_mm / f_stop * 1e-3 : 0.0; }

glm::dmat4 shiftedProjection(glm::dmat4 p, double dx, double dy) {
  for (int c = 0; c < 4; ++c) {
    p[c][0] += dx * p[c][3];
    p[c][1] += dy * p[c][3];
  }
  return p;
}

void lensView(const glm::dmat4& view, const glm::dmat4& projection, const glm::dvec2& offset, double focus, glm::dmat4& out_view,
              glm::dmat4& out_projection) {
  // In camera space the eye moves to (ox, oy, 0): every point moves by -offset. A point on the
  // focus plane (z = -focus) then projects P00 ox / focus to the left in NDC (P11 oy / focus
  // down): shift the projection back by that much.
  out_view = glm::translate(glm::dmat4(1.0), glm::dvec3(-offset, 0.0)) * view;
  out_projection = shiftedProjection(projection, projection[0][0] * offset.x / focus, projection[1][1] * offset.y / focus);
}

}  // namespace dusk::sequence
