// Integer-only maths for the 8-bit leader: binary angles, sin/cos, atan2, sqrt and
// angle wrapping. No float, no tables in RAM; identical results on every target.
// Measured maximum errors against double are in docs/protocol.md ("Fixed-point maths")
// and asserted by tests/common/fixmath_test.cpp.
#pragma once

#include <stdint.h>

#include "tandem/fixed.hpp"
#include "tandem/units.hpp"

namespace tandem {

// Q2.14 dimensionless: the range of sin/cos, with 1.0 exactly representable (16384).
using Q2_14 = Fixed<int16_t, 14, unit::None>;

// Binary angle: 65536 steps per turn (about 0.096 mrad). Addition wraps modulo one
// turn by construction (unsigned arithmetic), which is what headings need.
class Angle16 {
 public:
  constexpr Angle16() : raw_(0) {}
  static constexpr Angle16 from_raw(uint16_t raw) { return Angle16(raw); }
  // Exact fraction of a turn, e.g. from_turns<1, 4>() is +90 degrees.
  template <long long N, long long D>
  static constexpr Angle16 from_turns() {
    static_assert(D > 0, "denominator must be positive");
    return Angle16(static_cast<uint16_t>(
        static_cast<uint32_t>(static_cast<int32_t>(
            round_div<int64_t>(static_cast<int64_t>(N) * 65536, static_cast<int64_t>(D)) % 65536)) &
        0xFFFFu));
  }
  // Any milliradian value; wraps modulo 2*pi*1000 mrad.
  static Angle16 from_mrad(int32_t mrad);
  static Angle16 from_mrad(Milliradians16 mrad) {
    return from_mrad(static_cast<int32_t>(mrad.raw()));
  }

  constexpr uint16_t raw() const { return raw_; }
  // Raw value as a signed count in [-32768, 32767] (i.e. [-pi, pi)).
  constexpr int16_t signed_raw() const {
    return raw_ >= 32768u ? static_cast<int16_t>(static_cast<int32_t>(raw_) - 65536)
                          : static_cast<int16_t>(raw_);
  }
  // In [-3142, 3141] mrad.
  Milliradians16 to_mrad() const;

  constexpr Angle16 operator+(Angle16 o) const {
    return Angle16(static_cast<uint16_t>(raw_ + o.raw_));
  }
  constexpr Angle16 operator-(Angle16 o) const {
    return Angle16(static_cast<uint16_t>(raw_ - o.raw_));
  }
  constexpr Angle16 operator-() const { return Angle16(static_cast<uint16_t>(0u - raw_)); }
  constexpr bool operator==(Angle16 o) const { return raw_ == o.raw_; }
  constexpr bool operator!=(Angle16 o) const { return raw_ != o.raw_; }

 private:
  constexpr explicit Angle16(uint16_t raw) : raw_(raw) {}
  uint16_t raw_;
};

// sin and cos in Q2.14; max error 6.2e-5 (about one step), sin(90 deg) == 1 exactly.
Q2_14 sin(Angle16 a);
inline Q2_14 cos(Angle16 a) {
  return sin(a + Angle16::from_turns<1, 4>());
}

// Angle of the vector (x, y), any common scale; max error 1e-4 rad. atan2(0, 0) is 0.
Angle16 atan2(int32_t y, int32_t x);

// floor(sqrt(v)), exact.
uint16_t isqrt32(uint32_t v);
uint32_t isqrt64(uint64_t v);
// Euclidean length of (x, y), rounded down; exact for |x|, |y| < 2^31.
uint32_t hypot_floor(int32_t x, int32_t y);

// Wrap any milliradian value into [-pi, pi] (result in [-3142, 3142]); the period is
// 2*pi*1000 = 6283.185 mrad, handled to the nanoradian so large inputs do not drift.
Milliradians16 wrap_mrad(int32_t mrad);

// Shortest signed turn from `from` to `to` (the wrapped difference), in [-pi, pi).
constexpr int16_t shortest_turn(Angle16 from, Angle16 to) {
  return (to - from).signed_raw();
}

}  // namespace tandem
