// Deterministic random numbers for the renderer and its scenarios: xoshiro256** seeded
// through SplitMix64 (the same stream on every platform), plus a fast table-driven
// standard normal for per-pixel noise.
#pragma once

#include <stdint.h>

#include <cmath>

namespace tandem::render {

class Rng {
 public:
  explicit Rng(uint64_t seed) {
    for (auto& v : s_) {
      seed += 0x9E3779B97F4A7C15ull;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      v = z ^ (z >> 31);
    }
  }
  uint64_t next() {
    const uint64_t r = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return int(uniform() * n); }
  double normal() {  // Box-Muller
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

// Standard normal deviates from 21 random bits: linear interpolation in a 4097-entry
// quantile table, rescaled to unit variance exactly (tails cut at about 3.6 sigma).
class FastNormal {
 public:
  static const FastNormal& instance();
  // Three deviates per 64-bit draw.
  void three(uint64_t bits, float* z) const {
    for (int k = 0; k < 3; ++k)
      z[k] = nth(bits, k);
  }
  // The k-th of the three (k = 0..2), alone.
  float nth(uint64_t bits, int k) const {
    const uint32_t v = uint32_t(bits >> (21 * k)) & 0x1FFFFFu;
    const uint32_t i = v >> 9;
    const float f = float(v & 511u) * (1.0f / 512.0f);
    return table_[i] + f * (table_[i + 1] - table_[i]);
  }

 private:
  FastNormal();
  float table_[4097];
};

}  // namespace tandem::render
