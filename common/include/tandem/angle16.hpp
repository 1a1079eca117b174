// Binary angles: the type of every heading the leader computes with. The maths on
// them (mrad conversions, the one sine) is the leader core's (tandem/leader/angles.hpp);
// this header holds only the type, whose arithmetic wraps by construction.
#pragma once

#include <stdint.h>

#include "tandem/int_traits.hpp"

namespace tandem {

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

  constexpr uint16_t raw() const { return raw_; }
  // Raw value as a signed count in [-32768, 32767] (i.e. [-pi, pi)).
  constexpr int16_t signed_raw() const {
    return raw_ >= 32768u ? static_cast<int16_t>(static_cast<int32_t>(raw_) - 65536)
                          : static_cast<int16_t>(raw_);
  }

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

// Shortest signed turn from `from` to `to` (the wrapped difference), in [-pi, pi).
constexpr int16_t shortest_turn(Angle16 from, Angle16 to) {
  return (to - from).signed_raw();
}

}  // namespace tandem
