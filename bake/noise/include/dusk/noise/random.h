// Deterministic pseudo-random numbers for generators: SplitMix64 (Steele, Lea, Flood, "Fast
// splittable pseudorandom number generators", OOPSLA 2014) and integer hashing of lattice
// coordinates. Only integer arithmetic and exact conversions are used, so the same seed gives the
// same numbers with every compiler, flag set and machine (std:: distributions do not promise that).
#pragma once

#include <cstdint>

namespace dusk::noise {

// One SplitMix64 step: a bijective 64-bit mix.
constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Hash of a seed and up to three integer coordinates.
constexpr uint64_t hash(uint64_t seed, int64_t x, int64_t y = 0, int64_t z = 0) {
  uint64_t h = mix64(seed ^ 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ static_cast<uint64_t>(x));
  h = mix64(h ^ static_cast<uint64_t>(y));
  return mix64(h ^ static_cast<uint64_t>(z));
}

// [0, 1) with 24 random bits (exact in float).
constexpr float unitFloat(uint64_t bits) { return static_cast<float>(bits >> 40) * (1.0f / 16777216.0f); }
// [0, 1) with 53 random bits (exact in double).
constexpr double unitDouble(uint64_t bits) { return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0); }

class Rng {
 public:
  explicit constexpr Rng(uint64_t seed) : state_(seed) {}
  constexpr uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return mix64(state_);
  }
  constexpr float uniform() { return unitFloat(next()); }
  constexpr double uniformDouble() { return unitDouble(next()); }
  // An integer in [0, n), n > 0 (modulo; the bias of at most n / 2^64 is irrelevant here).
  constexpr uint64_t below(uint64_t n) { return next() % n; }

 private:
  uint64_t state_;
};

}  // namespace dusk::noise
