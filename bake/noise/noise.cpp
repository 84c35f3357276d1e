#include "bake/noise/noise.h"

#include <algorithm>
#include <cmath>

#include "bake/noise/random.h"

namespace dusk::noise {

namespace {

inline int wrap(int i, int p) {
  int r = i % p;
  return r < 0 ? r + p : r;
}

inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

// Lattice cell of x: wrapped index of the cell's corner, its neighbour, and the fraction.
struct Cell {
  int i0, i1;
  float t;
};
inline Cell cell(float x, int p) {
  float f = std::floor(x);
  int i = wrap(static_cast<int>(f), p);
  return {i, i + 1 == p ? 0 : i + 1, x - f};
}

constexpr float kGrad2[8][2] = {{1, 1}, {-1, 1}, {1, -1}, {-1, -1}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
constexpr float kGrad3[12][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1},
                                 {1, 0, -1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};

inline float grad2(uint8_t g, float x, float y) { return kGrad2[g][0] * x + kGrad2[g][1] * y; }
inline float grad3(uint8_t g, float x, float y, float z) { return kGrad3[g][0] * x + kGrad3[g][1] * y + kGrad3[g][2] * z; }

}  // namespace

ValueNoise2::ValueNoise2(uint64_t seed, int px, int py, Interp interp)
    : px_(std::max(px, 1)), py_(std::max(py, 1)), interp_(interp), values_(static_cast<size_t>(px_) * py_) {
  for (int y = 0; y < py_; ++y) {
    for (int x = 0; x < px_; ++x) values_[static_cast<size_t>(y) * px_ + x] = unitFloat(hash(seed, x, y));
  }
}

float ValueNoise2::operator()(float x, float y) const {
  Cell cx = cell(x, px_), cy = cell(y, py_);
  float u = interp_ == Interp::kQuintic ? fade(cx.t) : cx.t;
  float v = interp_ == Interp::kQuintic ? fade(cy.t) : cy.t;
  const float* r0 = &values_[static_cast<size_t>(cy.i0) * px_];
  const float* r1 = &values_[static_cast<size_t>(cy.i1) * px_];
  return lerp(lerp(r0[cx.i0], r0[cx.i1], u), lerp(r1[cx.i0], r1[cx.i1], u), v);
}

ValueNoise3::ValueNoise3(uint64_t seed, int px, int py, int pz, Interp interp)
    : px_(std::max(px, 1)), py_(std::max(py, 1)), pz_(std::max(pz, 1)), interp_(interp),
      values_(static_cast<size_t>(px_) * py_ * pz_) {
  size_t i = 0;
  for (int z = 0; z < pz_; ++z) {
    for (int y = 0; y < py_; ++y) {
      for (int x = 0; x < px_; ++x) values_[i++] = unitFloat(hash(seed, x, y, z));
    }
  }
}

float ValueNoise3::operator()(float x, float y, float z) const {
  Cell cx = cell(x, px_), cy = cell(y, py_), cz = cell(z, pz_);
  float u = interp_ == Interp::kQuintic ? fade(cx.t) : cx.t;
  float v = interp_ == Interp::kQuintic ? fade(cy.t) : cy.t;
  float w = interp_ == Interp::kQuintic ? fade(cz.t) : cz.t;
  auto at = [&](int xi, int yi, int zi) { return values_[(static_cast<size_t>(zi) * py_ + yi) * px_ + xi]; };
  float a = lerp(lerp(at(cx.i0, cy.i0, cz.i0), at(cx.i1, cy.i0, cz.i0), u), lerp(at(cx.i0, cy.i1, cz.i0), at(cx.i1, cy.i1, cz.i0), u), v);
  float b = lerp(lerp(at(cx.i0, cy.i0, cz.i1), at(cx.i1, cy.i0, cz.i1), u), lerp(at(cx.i0, cy.i1, cz.i1), at(cx.i1, cy.i1, cz.i1), u), v);
  return lerp(a, b, w);
}

PerlinNoise2::PerlinNoise2(uint64_t seed, int px, int py)
    : px_(std::max(px, 1)), py_(std::max(py, 1)), gradients_(static_cast<size_t>(px_) * py_) {
  for (int y = 0; y < py_; ++y) {
    for (int x = 0; x < px_; ++x) gradients_[static_cast<size_t>(y) * px_ + x] = static_cast<uint8_t>((hash(seed, x, y) >> 32) % 8);
  }
}

float PerlinNoise2::operator()(float x, float y) const {
  Cell cx = cell(x, px_), cy = cell(y, py_);
  auto g = [&](int xi, int yi) { return gradients_[static_cast<size_t>(yi) * px_ + xi]; };
  float n00 = grad2(g(cx.i0, cy.i0), cx.t, cy.t), n10 = grad2(g(cx.i1, cy.i0), cx.t - 1, cy.t);
  float n01 = grad2(g(cx.i0, cy.i1), cx.t, cy.t - 1), n11 = grad2(g(cx.i1, cy.i1), cx.t - 1, cy.t - 1);
  float u = fade(cx.t), v = fade(cy.t);
  return lerp(lerp(n00, n10, u), lerp(n01, n11, u), v);
}

PerlinNoise3::PerlinNoise3(uint64_t seed, int px, int py, int pz)
    : px_(std::max(px, 1)), py_(std::max(py, 1)), pz_(std::max(pz, 1)), gradients_(static_cast<size_t>(px_) * py_ * pz_) {
  size_t i = 0;
  for (int z = 0; z < pz_; ++z) {
    for (int y = 0; y < py_; ++y) {
      for (int x = 0; x < px_; ++x) gradients_[i++] = static_cast<uint8_t>((hash(seed, x, y, z) >> 32) % 12);
    }
  }
}

float PerlinNoise3::operator()(float x, float y, float z) const {
  Cell cx = cell(x, px_), cy = cell(y, py_), cz = cell(z, pz_);
  auto g = [&](int xi, int yi, int zi) { return gradients_[(static_cast<size_t>(zi) * py_ + yi) * px_ + xi]; };
  const float tx = cx.t, ty = cy.t, tz = cz.t;
  float n000 = grad3(g(cx.i0, cy.i0, cz.i0), tx, ty, tz), n100 = grad3(g(cx.i1, cy.i0, cz.i0), tx - 1, ty, tz);
  float n010 = grad3(g(cx.i0, cy.i1, cz.i0), tx, ty - 1, tz), n110 = grad3(g(cx.i1, cy.i1, cz.i0), tx - 1, ty - 1, tz);
  float n001 = grad3(g(cx.i0, cy.i0, cz.i1), tx, ty, tz - 1), n101 = grad3(g(cx.i1, cy.i0, cz.i1), tx - 1, ty, tz - 1);
  float n011 = grad3(g(cx.i0, cy.i1, cz.i1), tx, ty - 1, tz - 1), n111 = grad3(g(cx.i1, cy.i1, cz.i1), tx - 1, ty - 1, tz - 1);
  float u = fade(tx), v = fade(ty), w = fade(tz);
  return lerp(lerp(lerp(n000, n100, u), lerp(n010, n110, u), v), lerp(lerp(n001, n101, u), lerp(n011, n111, u), v), w);
}

WorleyNoise2::WorleyNoise2(uint64_t seed, int px, int py)
    : px_(std::max(px, 1)), py_(std::max(py, 1)), points_(static_cast<size_t>(px_) * py_ * 2) {
  for (int y = 0; y < py_; ++y) {
    for (int x = 0; x < px_; ++x) {
      uint64_t h = hash(seed, x, y);
      size_t i = (static_cast<size_t>(y) * px_ + x) * 2;
      points_[i] = unitFloat(h);
      points_[i + 1] = unitFloat(mix64(h));
    }
  }
}

WorleyResult WorleyNoise2::operator()(float x, float y) const {
  float fx = std::floor(x), fy = std::floor(y);
  int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  float tx = x - fx, ty = y - fy;
  float d1 = 1e9f, d2 = 1e9f;
  for (int dy = -1; dy <= 1; ++dy) {
    const int cy = wrap(iy + dy, py_);
    for (int dx = -1; dx <= 1; ++dx) {
      const float* pt = &points_[(static_cast<size_t>(cy) * px_ + wrap(ix + dx, px_)) * 2];
      float ex = dx + pt[0] - tx, ey = dy + pt[1] - ty;
      float d = ex * ex + ey * ey;
      if (d < d1) {
        d2 = d1;
        d1 = d;
      } else if (d < d2) {
        d2 = d;
      }
    }
  }
  return {std::sqrt(d1), std::sqrt(d2)};
}

WorleyNoise3::WorleyNoise3(uint64_t seed, int px, int py, int pz)
    : px_(std::max(px, 1)), py_(std::max(py, 1)), pz_(std::max(pz, 1)), points_(static_cast<size_t>(px_) * py_ * pz_ * 3) {
  size_t i = 0;
  for (int z = 0; z < pz_; ++z) {
    for (int y = 0; y < py_; ++y) {
      for (int x = 0; x < px_; ++x) {
        uint64_t h = hash(seed, x, y, z);
        points_[i++] = unitFloat(h);
        h = mix64(h);
        points_[i++] = unitFloat(h);
        points_[i++] = unitFloat(mix64(h));
      }
    }
  }
}

WorleyResult WorleyNoise3::operator()(float x, float y, float z) const {
  float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  int ix = static_cast<int>(fx), iy = static_cast<int>(fy), iz = static_cast<int>(fz);
  float tx = x - fx, ty = y - fy, tz = z - fz;
  int xs[3] = {wrap(ix - 1, px_), wrap(ix, px_), wrap(ix + 1, px_)};
  float d1 = 1e9f, d2 = 1e9f;
  for (int dz = -1; dz <= 1; ++dz) {
    const size_t zoff = static_cast<size_t>(wrap(iz + dz, pz_)) * py_;
    for (int dy = -1; dy <= 1; ++dy) {
      const size_t row = (zoff + wrap(iy + dy, py_)) * px_;
      for (int dx = -1; dx <= 1; ++dx) {
        const float* pt = &points_[(row + xs[dx + 1]) * 3];
        float ex = dx + pt[0] - tx, ey = dy + pt[1] - ty, ez = dz + pt[2] - tz;
        float d = ex * ex + ey * ey + ez * ez;
        if (d < d1) {
          d2 = d1;
          d1 = d;
        } else if (d < d2) {
          d2 = d;
        }
      }
    }
  }
  return {std::sqrt(d1), std::sqrt(d2)};
}

float InvertedWorley3::operator()(float x, float y, float z) const {
  return std::clamp(1.0f - noise(x, y, z).f1, 0.0f, 1.0f);
}

}  // namespace dusk::noise
