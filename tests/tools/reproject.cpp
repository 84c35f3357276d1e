// dusk_test_reproject --log-average A.exr [B.exr ...]: per file, a line of exp(mean(log(max(
// luminance, 1e-6)))) of its R, G, B (Rec.709 weights), a frame's log-average luminance; the
// mean luminance; and its dusk:exposure_scale (1 without one).
//
// dusk_test_reproject --motion A.exr B.exr: checks A's forward motion vectors (forward.u/v,
// pixels, y up) against the motion of each terrain pixel of A into B computed here from A's Z and
// both frames' matrices; prints the mean and largest difference in pixels and the pixel count.
//
// dusk_test_reproject A.exr B.exr: how far B's terrain moved from A's beyond the camera's own
// motion. Each pixel of B with a finite Z is taken back to world space through B's worldToCamera
// and worldToNDC, projected into A, and its expected distance compared with A's Z at that pixel.
// Prints the mean of min(|difference|, 50 m) over the pixels that land inside A on terrain away
// from silhouettes, and their count. A static surface gives (nearly) 0 apart from silhouettes; a pop gives a spike.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <glm/glm.hpp>

#include "dusk/error.h"
#include "dusk/io/exr_io.h"

namespace {

using dusk::Image;

// The EXR matrix (row-major, row vectors) as a glm matrix for column vectors: M_gl = transpose.
glm::dmat4 columnVector(const Image& img, const char* name) {
  auto it = img.matrices.find(name);
  if (it == img.matrices.end()) throw dusk::runtimeError(fmt::format("no {} matrix", name));
  glm::dmat4 m(1.0);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m[r][c] = it->second[static_cast<size_t>(r * 4 + c)];  // glm m[col][row]: transposed
  }
  return m;
}

constexpr float kSky = 60000.0f;

}  // namespace

// The world position of pixel (x, y) at distance z (along the view axis) of an image with
// camera-to-NDC `proj` and camera-to-world `world`.
glm::dvec4 worldOf(int x, int y, double z, int w, int h, const glm::dmat4& proj, const glm::dmat4& world) {
  // Camera-space point (X, Y, -z) whose projection is this pixel's centre: two linear equations
  // clip.x = nx clip.w, clip.y = ny clip.w in X and Y.
  const double nx = (x + 0.5) / w * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / h * 2.0;
  const glm::dvec4 ex = glm::dvec4(proj[0][0], proj[1][0], proj[2][0], proj[3][0]) - nx * glm::dvec4(proj[0][3], proj[1][3], proj[2][3], proj[3][3]);
  const glm::dvec4 ey = glm::dvec4(proj[0][1], proj[1][1], proj[2][1], proj[3][1]) - ny * glm::dvec4(proj[0][3], proj[1][3], proj[2][3], proj[3][3]);
  const double rx = -(ex.z * -z + ex.w), ry = -(ey.z * -z + ey.w);
  const double det = ex.x * ey.y - ex.y * ey.x;
  return world * glm::dvec4((rx * ey.y - ex.y * ry) / det, (ex.x * ry - rx * ey.x) / det, -z, 1.0);
}

int motionCheck(const Image& a, const Image& b) {
  const size_t za = *a.channelIndex("Z");
  const auto fu = a.channelIndex("forward.u"), fv = a.channelIndex("forward.v");
  if (!fu || !fv) throw dusk::runtimeError("A has no forward.u / forward.v channels");
  const glm::dmat4 a_view = columnVector(a, "worldToCamera"), a_ndc = columnVector(a, "worldToNDC"), b_ndc = columnVector(b, "worldToNDC");
  const glm::dmat4 a_proj = a_ndc * glm::inverse(a_view), a_world = glm::inverse(a_view);
  const int w = a.width, h = a.height;
  double sum = 0, worst = 0;
  long count = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double z = a.at(x, y, za);
      if (z >= kSky) continue;
      const glm::dvec4 clip = b_ndc * worldOf(x, y, z, w, h, a_proj, a_world);
      if (clip.w <= 0) continue;
      // Pixel displacement, y up (GL window coordinates): NDC difference x half the size.
      const double nx = (x + 0.5) / w * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / h * 2.0;
      const double du = (clip.x / clip.w - nx) * 0.5 * w, dv = (clip.y / clip.w - ny) * 0.5 * h;
      const double e = std::hypot(du - a.at(x, y, *fu), dv - a.at(x, y, *fv));
      sum += e;
      worst = std::max(worst, e);
      ++count;
    }
  }
  std::printf("%.6f %.6f %ld\n", count ? sum / static_cast<double>(count) : 0.0, worst, count);
  return 0;
}

// exp(mean(log(max(luminance, 1e-6)))) of R, G, B.
int logAverage(const Image& a) {
  const size_t r = *a.channelIndex("R"), g = *a.channelIndex("G"), b = *a.channelIndex("B"), nc = a.channelCount();
  double sum = 0, mean = 0;
  for (size_t p = 0; p < a.pixelCount(); ++p) {
    const float* px = &a.pixels[p * nc];
    const double y = 0.2126 * px[r] + 0.7152 * px[g] + 0.0722 * px[b];
    sum += std::log(std::max(y, 1e-6));
    mean += y;
  }
  double scale = 1.0;
  for (const char* key : {"exposure_scale", "dusk:exposure_scale"}) {
    auto it = a.attributes.find(key);
    if (it != a.attributes.end() && std::holds_alternative<float>(it->second)) scale = std::get<float>(it->second);
  }
  const double n = static_cast<double>(a.pixelCount());
  std::printf("%.9g %.9g %.9g\n", std::exp(sum / n), mean / n, scale);
  return 0;
}

// The mean clamped difference of B's terrain reprojected into A.
int residual(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw dusk::runtimeError("the images differ in size");
  const size_t za = *a.channelIndex("Z"), zb = *b.channelIndex("Z");
  const glm::dmat4 b_view = columnVector(b, "worldToCamera"), b_ndc = columnVector(b, "worldToNDC");
  const glm::dmat4 a_view = columnVector(a, "worldToCamera"), a_ndc = columnVector(a, "worldToNDC");
  const glm::dmat4 b_proj = b_ndc * glm::inverse(b_view), b_world = glm::inverse(b_view);
  const int w = b.width, h = b.height;
  double sum = 0;
  long count = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double z = b.at(x, y, zb);
      if (z >= kSky) continue;
      const glm::dvec4 world = worldOf(x, y, z, w, h, b_proj, b_world);
      const glm::dvec4 clip = a_ndc * world;
      if (clip.w <= 0) continue;
      const double ax = (clip.x / clip.w + 1.0) * 0.5 * w, ay = (1.0 - clip.y / clip.w) * 0.5 * h;
      if (ax < 0 || ay < 0 || ax >= w || ay >= h) continue;
      const double expected = -(a_view * world).z;
      const int px = static_cast<int>(ax), py = static_cast<int>(ay);
      const double actual = a.at(px, py, za);
      if (actual >= kSky) continue;
      // Skip silhouettes, where the nearest pixel may lie on another surface: A's Z must be
      // smooth around the pixel (within 10% over its 3x3 neighbourhood).
      double lo = actual, hi = actual;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const double n = a.at(std::clamp(px + dx, 0, w - 1), std::clamp(py + dy, 0, h - 1), za);
          lo = std::min(lo, n);
          hi = std::max(hi, n);
        }
      }
      if (hi - lo > 0.1 * actual) continue;
      sum += std::min(std::abs(actual - expected), 50.0);
      ++count;
    }
  }
  std::printf("%.6f %ld\n", count ? sum / static_cast<double>(count) : 0.0, count);
  return 0;
}

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (argc >= 3 && mode == "--log-average") {
      for (int i = 2; i < argc; ++i) logAverage(dusk::io::readExr(argv[i]));
      return 0;
    }
    if (argc == 4 && mode == "--motion") return motionCheck(dusk::io::readExr(argv[2]), dusk::io::readExr(argv[3]));
    if (argc == 3 && mode.rfind("--", 0) != 0) return residual(dusk::io::readExr(argv[1]), dusk::io::readExr(argv[2]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dusk_test_reproject: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: dusk_test_reproject [--motion] A.exr B.exr | --log-average A.exr [B.exr ...]\n");
  return 2;
}
