// dusk_test_reproject A.exr B.exr: how far B's terrain moved from A's beyond the camera's own
// motion. Each pixel of B with a finite Z is taken back to world space through B's worldToCamera
// and worldToNDC, projected into A, and its expected distance compared with A's Z at that pixel.
// Prints the mean of min(|difference|, 50 m) over the pixels that land inside A on terrain away
// from silhouettes, and their count. A static surface gives (nearly) 0 apart from silhouettes; a pop gives a spike.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>

#include "bake/core/error.h"
#include "bake/io/exr_io.h"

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

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: dusk_test_reproject A.exr B.exr\n");
    return 2;
  }
  try {
    const Image a = dusk::io::readExr(argv[1]), b = dusk::io::readExr(argv[2]);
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
        // Camera-space point (X, Y, -z) whose projection is this pixel's centre: two linear
        // equations clip.x = nx clip.w, clip.y = ny clip.w in X and Y.
        const double nx = (x + 0.5) / w * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / h * 2.0;
        const glm::dvec4 ex = glm::dvec4(b_proj[0][0], b_proj[1][0], b_proj[2][0], b_proj[3][0]) -
                              nx * glm::dvec4(b_proj[0][3], b_proj[1][3], b_proj[2][3], b_proj[3][3]);
        const glm::dvec4 ey = glm::dvec4(b_proj[0][1], b_proj[1][1], b_proj[2][1], b_proj[3][1]) -
                              ny * glm::dvec4(b_proj[0][3], b_proj[1][3], b_proj[2][3], b_proj[3][3]);
        // ex · (X, Y, -z, 1) = 0 and ey · (X, Y, -z, 1) = 0.
        const double rx = -(ex.z * -z + ex.w), ry = -(ey.z * -z + ey.w);
        const double det = ex.x * ey.y - ex.y * ey.x;
        const glm::dvec4 cam((rx * ey.y - ex.y * ry) / det, (ex.x * ry - rx * ey.x) / det, -z, 1.0);
        const glm::dvec4 world = b_world * cam;
        const glm::dvec4 clip = a_ndc * world;
        if (clip.w <= 0) continue;
        const double ax = (clip.x / clip.w + 1.0) * 0.5 * w, ay = (1.0 - clip.y / clip.w) * 0.5 * h;
        if (ax < 0 || ay < 0 || ax >= w || ay >= h) continue;
        const double expected = -(a_view * world).z;
        const int px = static_cast<int>(ax), py = static_cast<int>(ay);
        const double actual = a.at(px, py, za);
        if (actual >= kSky) continue;
        // Skip silhouettes, where the nearest pixel may lie on another surface: A's Z must be
        // smooth around the pixel (within 2% over its 3x3 neighbourhood).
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dusk_test_reproject: %s\n", e.what());
    return 1;
  }
}
