// Q-format fixed-point numbers with an explicit storage type, fraction bits and unit.
//
//   Fixed<int16_t, 15, unit::FractionOfMax>   Q1.15, raw 32767 = 0.99997
//   Fixed<int32_t, 8, unit::Millimetre>       Q23.8 millimetres
//
// Arithmetic is defined for every input: results round to nearest (ties away from
// zero) and saturate at the storage range; there is no overflow UB. The same code
// gives bit-identical results on AVR, ARM and x86 (proven by tests/vectors). These are
// the protocol's value types; the integer maths on them (products, shifts, the sine)
// is the leader core's (tandem/leader/arith.hpp, angles.hpp), the only code that
// computes in fixed point; the hosts convert to double.
#pragma once

#include <stdint.h>

#include "tandem/int_traits.hpp"

namespace tandem {

namespace unit {
// Dimensionless (pure number, gain, ratio).
struct None {
  static const char* symbol() { return "1"; }
};
}  // namespace unit

template <typename Rep, int Frac, typename Unit = unit::None>
class Fixed {
  static_assert(Frac >= 0 && Frac < IntTraits<Rep>::bits, "fraction bits must fit the storage");

 public:
  using RepType = Rep;
  using UnitType = Unit;
  static constexpr int kFracBits = Frac;

  constexpr Fixed() : raw_(0) {}

  static constexpr Fixed from_raw(Rep raw) { return Fixed(raw, 0); }

  // The exact constant N/D, rounded to the nearest step; out of range is a compile error.
  // Prefer this for shared constants: it is exact on the AVR, where double is 32 bits.
  template <long long N, long long D = 1>
  static constexpr Fixed from_ratio() {
    static_assert(D > 0, "denominator must be positive");
    static_assert(N < (1LL << (62 - Frac)) && N > -(1LL << (62 - Frac)),
                  "numerator too large for exact conversion");
    static_assert(ratio_raw(N, D) <= IntTraits<Rep>::max && ratio_raw(N, D) >= IntTraits<Rep>::min,
                  "constant out of range of this fixed-point type");
    return from_raw(static_cast<Rep>(ratio_raw(N, D)));
  }

  // Integer value (in the unit), saturating.
  static constexpr Fixed from_int(int32_t v) {
    return from_raw(saturate<Rep>(static_cast<int64_t>(v) * (static_cast<int64_t>(1) << Frac)));
  }

  // Nearest representable value, saturating; NaN maps to 0. Not bit-exact across
  // targets when the argument is computed in double (32-bit on the AVR).
  static constexpr Fixed from_double(double v) {
    return !(v == v)                                                 ? Fixed()
           : v * scale() >= static_cast<double>(IntTraits<Rep>::max) ? max()
           : v * scale() <= static_cast<double>(IntTraits<Rep>::min)
               ? min()
               : from_raw(static_cast<Rep>(v * scale() + (v >= 0 ? 0.5 : -0.5)));
  }

  static constexpr Fixed max() { return from_raw(IntTraits<Rep>::max); }
  static constexpr Fixed min() { return from_raw(IntTraits<Rep>::min); }
  // One step, 2^-Frac of the unit.
  static constexpr Fixed epsilon() { return from_raw(1); }
  static constexpr double scale() { return static_cast<double>(1LL << Frac); }

  constexpr Rep raw() const { return raw_; }
  constexpr double to_double() const { return static_cast<double>(raw_) / scale(); }
  // Integer part, rounded to nearest (ties away from zero).
  constexpr int32_t round_to_int() const {
    return Frac == 0 ? static_cast<int32_t>(raw_)
                     : static_cast<int32_t>(round_shift<int64_t>(raw_, Frac == 0 ? 1 : Frac));
  }

  constexpr Fixed operator+(Fixed o) const {
    return from_raw(saturate<Rep>(wide(raw_) + wide(o.raw_)));
  }
  constexpr Fixed operator-(Fixed o) const {
    return from_raw(saturate<Rep>(wide(raw_) - wide(o.raw_)));
  }
  constexpr Fixed operator-() const { return from_raw(saturate<Rep>(-wide(raw_))); }
  Fixed& operator+=(Fixed o) { return *this = *this + o; }
  Fixed& operator-=(Fixed o) { return *this = *this - o; }

  constexpr bool operator==(Fixed o) const { return raw_ == o.raw_; }
  constexpr bool operator!=(Fixed o) const { return raw_ != o.raw_; }
  constexpr bool operator<(Fixed o) const { return raw_ < o.raw_; }
  constexpr bool operator<=(Fixed o) const { return raw_ <= o.raw_; }
  constexpr bool operator>(Fixed o) const { return raw_ > o.raw_; }
  constexpr bool operator>=(Fixed o) const { return raw_ >= o.raw_; }

 private:
  constexpr Fixed(Rep raw, int) : raw_(raw) {}
  static constexpr int64_t wide(Rep v) { return static_cast<int64_t>(v); }
  // N/D in raw steps, rounded to nearest.
  static constexpr int64_t ratio_raw(int64_t n, int64_t d) {
    return round_div<int64_t>(n * (static_cast<int64_t>(1) << Frac), d);
  }
  Rep raw_;
};

}  // namespace tandem
