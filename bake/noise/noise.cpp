// Lattice and cellular noise; see noise.h. K. Perlin, "Improving Noise" (SIGGRAPH 2002); S. Worley,
// "A Cellular Texture Basis Function" (SIGGRAPH 1996).
#include "dusk/noise/noise.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dusk/noise/random.h"

namespace dusk::noise {

namespace {

inline int wrap(int i, int p) {
  int r = i % p;
  return r < 0 ? r + p : r;
}

// Worley's F1/F2 bookkeeping: d1 <= d2 are the two smallest squared distances seen so far.
inline void keepTwoNearest(float d, float& d1, float& d2) {
  if (d < d1) {
    d2 = d1;
    d1 = d;
  } else if (d < d2) {
    d2 = d;
  }
}

inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

// floor() for the float range of lattice coordinates, without the slow SSE2 emulation of std::floor.
inline int fastFloor(float x) {
  const int i = static_cast<int>(x);
  return x < static_cast<float>(i) ? i - 1 : i;
}
inline int fastCeil(double x) {
  const int i = static_cast<int>(x);
  return x > static_cast<double>(i) ? i + 1 : i;
}

// Lattice cell of x: wrapped index of the cell's corner, its neighbour, and the fraction.
struct Cell {
  int i0, i1;
  float t;
};
inline Cell cell(float x, int p) {
  const int f = fastFloor(x);
  const int i = wrap(f, p);
  return {i, i + 1 == p ? 0 : i + 1, x - static_cast<float>(f)};
}

// Walks a row of samples x0 + i * step (step > 0) cell by cell: on_cell(a, b, next) with the
// wrapped lattice indices of the cell's two x lines (next: the previous cell's b is this a), then sample(i, t) for every sample in the cell with
// t = x - floor(x). The inner loop has no branches, so the compiler vectorizes it.
template <typename OnCell, typename Sample>
inline void forCells(float x0, float step, int count, int period, OnCell on_cell, Sample sample) {
  // Regular case (texture rows: an integer number m of samples per cell, the first one in the
  // first m): the fractions repeat in every cell, so they are computed once.
  const int m = static_cast<int>(std::lround(1.0 / static_cast<double>(step)));
  const int first = fastFloor(x0);
  const float phase = x0 - static_cast<float>(first);
  constexpr int kMaxRegular = 512;
  if (m >= 2 && m <= kMaxRegular && std::fabs(static_cast<double>(m) * step - 1.0) < 1e-6 && phase < step) {
    float t[kMaxRegular];
    for (int j = 0; j < m; ++j) t[j] = phase + static_cast<float>(j) * step;
    int a = wrap(first, period);
    for (int k = 0; k < count; k += m) {
      on_cell(a, a + 1 == period ? 0 : a + 1, k > 0);
      const int n = std::min(m, count - k);
      for (int j = 0; j < n; ++j) sample(k + j, t[j]);
      a = a + 1 == period ? 0 : a + 1;
    }
    return;
  }
  const double inv_step = 1.0 / static_cast<double>(step);
  int i = 0, a = -1, ix = 0;
  while (i < count) {
    const int cell_x = fastFloor(x0 + static_cast<float>(i) * step);
    const float fx = static_cast<float>(cell_x);
    // Cells come in order: step the wrapped index instead of dividing (a wrap per cell is costly),
    // and tell on_cell when the new cell's left line is the previous cell's right one.
    const bool next = a >= 0 && cell_x == ix + 1;
    a = next ? (a + 1 == period ? 0 : a + 1) : wrap(cell_x, period);
    ix = cell_x;
    const int end = std::clamp(fastCeil((static_cast<double>(ix) + 1.0 - x0) * inv_step), i + 1, count);
    on_cell(a, a + 1 == period ? 0 : a + 1, next);
    for (int k = i; k < end; ++k) sample(k, (x0 + static_cast<float>(k) * step) - fx);
    i = end;
  }
}

// A row of gradient noise: on each lattice line x = a the y(/z)-interpolated corner terms are
// slope * (x - a) + offset; line(a, slope, offset) computes them, shared by neighbouring cells.
template <typename Line>
inline void addGradientRow(float x0, float step, int count, int period, Line line, float* out, float weight) {
  float s0 = 0, o0 = 0, s1 = 0, o1 = 0;
  forCells(x0, step, count, period, [&](int a, int b, bool next) {
    if (next) {
      s0 = s1;
      o0 = o1;
    } else {
      line(a, s0, o0);
    }
    line(b, s1, o1);
  }, [&](int k, float t) { out[k] += weight * lerp(s0 * t + o0, s1 * (t - 1.0f) + o1, fade(t)); });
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

void ValueNoise2::addRow(float x0, float step, float y, int count, float* out, float weight) const {
  const Cell cy = cell(y, py_);
  const float v = interp_ == Interp::kQuintic ? fade(cy.t) : cy.t;
  const float* r0 = &values_[static_cast<size_t>(cy.i0) * px_];
  const float* r1 = &values_[static_cast<size_t>(cy.i1) * px_];
  float e0 = 0, e1 = 0;  // the row's values at the cell's two x lattice lines
  const bool quintic = interp_ == Interp::kQuintic;
  forCells(x0, step, count, px_, [&](int a, int b, bool next) {
    e0 = next ? e1 : lerp(r0[a], r1[a], v);
    e1 = lerp(r0[b], r1[b], v);
  }, [&](int k, float t) { out[k] += weight * lerp(e0, e1, quintic ? fade(t) : t); });
}

void ValueNoise3::addRow(float x0, float step, float y, float z, int count, float* out, float weight) const {
  const Cell cy = cell(y, py_), cz = cell(z, pz_);
  const float v = interp_ == Interp::kQuintic ? fade(cy.t) : cy.t;
  const float w = interp_ == Interp::kQuintic ? fade(cz.t) : cz.t;
  const float* r00 = &values_[(static_cast<size_t>(cz.i0) * py_ + cy.i0) * px_];
  const float* r10 = &values_[(static_cast<size_t>(cz.i0) * py_ + cy.i1) * px_];
  const float* r01 = &values_[(static_cast<size_t>(cz.i1) * py_ + cy.i0) * px_];
  const float* r11 = &values_[(static_cast<size_t>(cz.i1) * py_ + cy.i1) * px_];
  auto edge = [&](int a) { return lerp(lerp(r00[a], r10[a], v), lerp(r01[a], r11[a], v), w); };
  float e0 = 0, e1 = 0;
  const bool quintic = interp_ == Interp::kQuintic;
  forCells(x0, step, count, px_, [&](int a, int b, bool next) {
    e0 = next ? e1 : edge(a);
    e1 = edge(b);
  }, [&](int k, float t) { out[k] += weight * lerp(e0, e1, quintic ? fade(t) : t); });
}

void PerlinNoise2::addRow(float x0, float step, float y, int count, float* out, float weight) const {
  const Cell cy = cell(y, py_);
  const float v = fade(cy.t), ty = cy.t;
  const uint8_t* g0 = &gradients_[static_cast<size_t>(cy.i0) * px_];
  const uint8_t* g1 = &gradients_[static_cast<size_t>(cy.i1) * px_];
  auto line = [&](int a, float& slope, float& offset) {
    const float* ga = kGrad2[g0[a]];
    const float* gb = kGrad2[g1[a]];
    slope = lerp(ga[0], gb[0], v);
    offset = lerp(ga[1] * ty, gb[1] * (ty - 1.0f), v);
  };
  addGradientRow(x0, step, count, px_, line, out, weight);
}

void PerlinNoise3::addRow(float x0, float step, float y, float z, int count, float* out, float weight) const {
  const Cell cy = cell(y, py_), cz = cell(z, pz_);
  const float v = fade(cy.t), w = fade(cz.t), ty = cy.t, tz = cz.t;
  const uint8_t* g00 = &gradients_[(static_cast<size_t>(cz.i0) * py_ + cy.i0) * px_];
  const uint8_t* g10 = &gradients_[(static_cast<size_t>(cz.i0) * py_ + cy.i1) * px_];
  const uint8_t* g01 = &gradients_[(static_cast<size_t>(cz.i1) * py_ + cy.i0) * px_];
  const uint8_t* g11 = &gradients_[(static_cast<size_t>(cz.i1) * py_ + cy.i1) * px_];
  auto line = [&](int a, float& slope, float& offset) {
    const float* p00 = kGrad3[g00[a]];
    const float* p10 = kGrad3[g10[a]];
    const float* p01 = kGrad3[g01[a]];
    const float* p11 = kGrad3[g11[a]];
    slope = lerp(lerp(p00[0], p10[0], v), lerp(p01[0], p11[0], v), w);
    offset = lerp(lerp(p00[1] * ty + p00[2] * tz, p10[1] * (ty - 1.0f) + p10[2] * tz, v),
                  lerp(p01[1] * ty + p01[2] * (tz - 1.0f), p11[1] * (ty - 1.0f) + p11[2] * (tz - 1.0f), v), w);
  };
  addGradientRow(x0, step, count, px_, line, out, weight);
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
      keepTwoNearest(d, d1, d2);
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
        keepTwoNearest(d, d1, d2);
      }
    }
  }
  return {std::sqrt(d1), std::sqrt(d2)};
}

void WorleyNoise3::f1Row(float x0, float step, float y, float z, int count, float* out) const {
  const float fy = std::floor(y), fz = std::floor(z);
  const int iy = static_cast<int>(fy), iz = static_cast<int>(fz);
  const float ty = y - fy, tz = z - fz;
  // The 9 (dy, dz) neighbour rows of this sample row, and per column of cells (dx = -1, 0, 1)
  // the candidates' x offsets and squared (y, z) distances. Moving one cell along x reuses two
  // of the three columns.
  size_t rows[9];
  float row_dy[9], row_dz[9];
  for (int dz = -1, k = 0; dz <= 1; ++dz) {
    const size_t zoff = static_cast<size_t>(wrap(iz + dz, pz_)) * py_;
    for (int dy = -1; dy <= 1; ++dy, ++k) {
      rows[k] = (zoff + wrap(iy + dy, py_)) * px_;
      row_dy[k] = static_cast<float>(dy) - ty;
      row_dz[k] = static_cast<float>(dz) - tz;
    }
  }
  // 27 candidates (3 columns of 9) plus one pad that never wins, for 4-wide SSE.
  alignas(16) float cand_x[28] = {};
  alignas(16) float cand_c[28] = {};
  cand_c[27] = 1e9f;
  auto load = [&](int slot, int cell_x, float dx) {
    const int wx = wrap(cell_x, px_);
    for (int k = 0; k < 9; ++k) {
      const float* pt = &points_[(rows[k] + wx) * 3];
      const float ey = row_dy[k] + pt[1], ez = row_dz[k] + pt[2];
      cand_x[slot * 9 + k] = dx + pt[0];
      cand_c[slot * 9 + k] = ey * ey + ez * ez;
    }
  };
  int current = std::numeric_limits<int>::min();
  for (int i = 0; i < count; ++i) {
    const float x = x0 + static_cast<float>(i) * step;
    const float fx = std::floor(x);
    const int ix = static_cast<int>(fx);
    if (ix == current + 1) {
      // Shift: the old centre and right columns become the left and centre ones.
      for (int k = 0; k < 18; ++k) {
        cand_x[k] = cand_x[k + 9] - 1.0f;
        cand_c[k] = cand_c[k + 9];
      }
      load(2, ix + 1, 1.0f);
      current = ix;
    } else if (ix != current) {
      load(0, ix - 1, -1.0f);
      load(1, ix, 0.0f);
      load(2, ix + 1, 1.0f);
      current = ix;
    }
    const __m128 t = _mm_set1_ps(x - fx);
    __m128 m = _mm_set1_ps(1e9f);
    for (int j = 0; j < 28; j += 4) {
      const __m128 e = _mm_sub_ps(_mm_load_ps(cand_x + j), t);
      m = _mm_min_ps(m, _mm_add_ps(_mm_mul_ps(e, e), _mm_load_ps(cand_c + j)));
    }
    m = _mm_min_ps(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(2, 3, 0, 1)));
    m = _mm_min_ps(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(1, 0, 3, 2)));
    const float d1 = _mm_cvtss_f32(m);
    out[i] = std::sqrt(d1);
  }
}

float InvertedWorley3::operator()(float x, float y, float z) const {
  return std::clamp(1.0f - noise(x, y, z).f1, 0.0f, 1.0f);
}

}  // namespace dusk::noise
