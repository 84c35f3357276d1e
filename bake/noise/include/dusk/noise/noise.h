// Periodic noise primitives (the report's chapter 5, and the usual modern set), 2D and 3D.
//
// Every function tiles exactly: with periods (px, py[, pz]) in lattice cells, f(x + px, y) = f(x, y)
// and so on. Lattice values, gradients and feature points come from an integer hash of the seed
// and the wrapped lattice coordinates (dusk/noise/random.h), precomputed into per-period tables,
// so results are identical with every compiler and flag set and sampling is a few table lookups.
//  - ValueNoise: lattice values uniform in [0, 1), interpolated linearly or with the quintic fade
//    6t^5 - 15t^4 + 10t^3 (C2). Range [0, 1).
//  - PerlinNoise: Perlin's improved gradient noise (Perlin, "Improving Noise", SIGGRAPH 2002):
//    quintic fade, 12 edge-midpoint gradients in 3D, 8 unit gradients in 2D. Range about [-1, 1].
//  - WorleyNoise: cellular noise (Worley, "A Cellular Texture Basis Function", SIGGRAPH 1996),
//    one feature point per cell, F1 and F2 Euclidean distances in cell units. F1 in [0, ~0.87 (2D)
//    / ~1.2 (3D)], F2 >= F1.
//  - fbm(): fractional Brownian motion over octaves with an integer lacunarity (so that every
//    octave's period is an integer multiple and the sum still tiles) and a gain.
// Coordinates are in lattice cells; a texture of N texels with P cells samples x = (i + 0.5) P / N.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dusk::noise {

enum class Interp { kLinear, kQuintic };

class ValueNoise2 {
 public:
  ValueNoise2(uint64_t seed, int px, int py, Interp interp = Interp::kQuintic);
  float operator()(float x, float y) const;
  // Adds weight * f(x0 + i * step, y) to out[i] for i < count: operator()'s values up to float rounding, a
  // row at a time (the y interpolation is done once per lattice cell).
  void addRow(float x0, float step, float y, int count, float* out, float weight) const;

 private:
  int px_, py_;
  Interp interp_;
  std::vector<float> values_;
};

class ValueNoise3 {
 public:
  ValueNoise3(uint64_t seed, int px, int py, int pz, Interp interp = Interp::kQuintic);
  float operator()(float x, float y, float z) const;
  // Adds weight * f(x0 + i * step, y, z) to out[i] for i < count: operator()'s values up to float rounding,
  // a row at a time (the y and z interpolation is done once per lattice cell).
  void addRow(float x0, float step, float y, float z, int count, float* out, float weight) const;

 private:
  int px_, py_, pz_;
  Interp interp_;
  std::vector<float> values_;
};

class PerlinNoise2 {
 public:
  PerlinNoise2(uint64_t seed, int px, int py);
  float operator()(float x, float y) const;
  // Adds weight * f(x0 + i * step, y) to out[i] for i < count: operator()'s values up to float rounding, a
  // row at a time (the y interpolation is done once per lattice cell).
  void addRow(float x0, float step, float y, int count, float* out, float weight) const;

 private:
  int px_, py_;
  std::vector<uint8_t> gradients_;
};

class PerlinNoise3 {
 public:
  PerlinNoise3(uint64_t seed, int px, int py, int pz);
  float operator()(float x, float y, float z) const;
  // Adds weight * f(x0 + i * step, y, z) to out[i] for i < count: operator()'s values up to float rounding,
  // a row at a time (the y and z interpolation is done once per lattice cell).
  void addRow(float x0, float step, float y, float z, int count, float* out, float weight) const;

 private:
  int px_, py_, pz_;
  std::vector<uint8_t> gradients_;
};

struct WorleyResult {
  float f1 = 0;
  float f2 = 0;
};

class WorleyNoise2 {
 public:
  WorleyNoise2(uint64_t seed, int px, int py);
  WorleyResult operator()(float x, float y) const;

 private:
  int px_, py_;
  std::vector<float> points_;  // 2 per cell: the feature point's offset in [0, 1)^2
};

class WorleyNoise3 {
 public:
  WorleyNoise3(uint64_t seed, int px, int py, int pz);
  WorleyResult operator()(float x, float y, float z) const;
  // F1 at the `count` points (x0 + i * step, y, z): the same values as operator(), computed a row
  // at a time (the candidate points of a cell are gathered once for all samples in it).
  void f1Row(float x0, float step, float y, float z, int count, float* out) const;

 private:
  int px_, py_, pz_;
  std::vector<float> points_;  // 3 per cell
};

struct FbmParams {
  int octaves = 4;
  int lacunarity = 2;  // integer: every octave tiles with the base period times lacunarity^o
  float gain = 0.5f;
};

// Sum over octaves o of gain^o * noise_o(x * lacunarity^o), divided by the sum of the weights, so
// the result keeps the range of one octave. noise_o is made by make(seed_o, period * lacunarity^o)
// with seed_o = hash(seed, o); Noise is any of the classes above (Worley: pass a wrapper).
template <typename Noise, typename Make>
class Fbm {
 public:
  Fbm(const FbmParams& p, Make make) : params_(p) {
    int scale = 1;
    float amp = 1.0f, total = 0.0f;
    for (int o = 0; o < p.octaves; ++o) {
      octaves_.push_back(make(o, scale));
      scales_.push_back(static_cast<float>(scale));
      weights_.push_back(amp);
      total += amp;
      amp *= p.gain;
      scale *= p.lacunarity;
    }
    for (float& w : weights_) w /= total;
  }
  // out[i] = fbm(x0 + i * step, rest...) for i < count, using the octaves' addRow.
  template <typename... Rest>
  void row(float x0, float step, int count, float* out, Rest... rest) const {
    std::fill(out, out + count, 0.0f);
    for (size_t o = 0; o < octaves_.size(); ++o) {
      const float k = scales_[o];
      octaves_[o].addRow(x0 * k, step * k, (rest * k)..., count, out, weights_[o]);
    }
  }
  template <typename... Coords>
  float operator()(Coords... c) const {
    float sum = 0.0f;
    for (size_t o = 0; o < octaves_.size(); ++o) sum += weights_[o] * octaves_[o]((c * scales_[o])...);
    return sum;
  }

 private:
  FbmParams params_;
  std::vector<Noise> octaves_;
  std::vector<float> scales_;
  std::vector<float> weights_;
};

// Inverted Worley F1 (1 - F1, clamped to [0, 1]): the billowy cells used for cloud shapes.
struct InvertedWorley3 {
  WorleyNoise3 noise;
  float operator()(float x, float y, float z) const;
};

// The quintic fade and a linear remap, shared by the generators.
inline float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
inline float remap(float v, float lo, float hi, float new_lo, float new_hi) {
  return new_lo + (v - lo) * (new_hi - new_lo) / (hi - lo);
}

}  // namespace dusk::noise
