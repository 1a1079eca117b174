// Q-format fixed-point numbers with an explicit storage type, fraction bits and unit.
//
//   Fixed<int16_t, 15, unit::FractionOfMax>   Q1.15, raw 32767 = 0.99997
//   Fixed<int32_t, 8, unit::Millimetre>       Q23.8 millimetres
//
// Arithmetic is defined for every input: results round to nearest (ties away from
// zero) and saturate at the storage range; there is no overflow UB. The same code
// gives bit-identical results on AVR, ARM and x86 (proven by tests/vectors).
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

namespace detail {
template <bool Fits32>
struct AccSel {
  using type = int64_t;
};
template <>
struct AccSel<true> {
  using type = int32_t;
};
// Signed accumulator wide enough for the product of two raw values: int32_t when
// it fits (cheap on the AVR), otherwise int64_t.
template <typename A, typename B>
struct MulAcc {
  static constexpr int mag_bits = (IntTraits<A>::bits - (IntTraits<A>::is_signed ? 1 : 0)) +
                                  (IntTraits<B>::bits - (IntTraits<B>::is_signed ? 1 : 0));
  static_assert(mag_bits <= 62, "product does not fit 64 bits; narrow an operand first");
  using type = typename AccSel<(mag_bits <= 30)>::type;
};

template <typename W, typename R>
constexpr R shift_saturate(W v, int shift) {
  return shift > 0    ? saturate<R>(round_shift<W>(v, shift))
         : shift == 0 ? saturate<R>(v)
                      : (v > (IntTraits<W>::max >> -shift) ? IntTraits<R>::max
                         : v < -(IntTraits<W>::max >> -shift)
                             ? IntTraits<R>::min
                             : saturate<R>(v * (static_cast<W>(1) << -shift)));
}
}  // namespace detail

// a * b expressed in R, rounded and saturated. The caller names the result type,
// and with it the unit: mul<MmPerS16>(gain, error_mm).
template <typename R, typename RA, int FA, typename UA, typename RB, int FB, typename UB>
constexpr R mul(Fixed<RA, FA, UA> a, Fixed<RB, FB, UB> b) {
  using Acc = typename detail::MulAcc<RA, RB>::type;
  return R::from_raw(detail::shift_saturate<Acc, typename R::RepType>(
      static_cast<Acc>(a.raw()) * static_cast<Acc>(b.raw()), FA + FB - R::kFracBits));
}

// a / b expressed in R, rounded and saturated. Division by zero saturates towards
// the sign of a (0/0 gives 0): defined, never a trap.
template <typename R, typename RA, int FA, typename UA, typename RB, int FB, typename UB>
constexpr R div(Fixed<RA, FA, UA> a, Fixed<RB, FB, UB> b) {
  static_assert(IntTraits<RA>::bits <= 32 && IntTraits<RB>::bits <= 32, "operands up to 32 bits");
  static_assert(R::kFracBits - FA + FB >= 0 && R::kFracBits - FA + FB <= 30,
                "result scale out of range for div");
  return b.raw() == 0
             ? (a.raw() > 0   ? R::max()
                : a.raw() < 0 ? R::min()
                              : R())
             : R::from_raw(saturate<typename R::RepType>(round_div<int64_t>(
                   (b.raw() < 0 ? -1 : 1) * static_cast<int64_t>(a.raw()) *
                       (static_cast<int64_t>(1) << (R::kFracBits - FA + FB)),
                   b.raw() < 0 ? -static_cast<int64_t>(b.raw()) : static_cast<int64_t>(b.raw()))));
}

// Change storage and/or fraction bits within the same unit, rounded and saturated.
template <typename R, typename RA, int FA, typename UA>
constexpr R convert(Fixed<RA, FA, UA> a) {
  static_assert(IsSame<typename R::UnitType, UA>::value, "convert keeps the unit; use unit_cast");
  return R::from_raw(detail::shift_saturate<int64_t, typename R::RepType>(
      static_cast<int64_t>(a.raw()), FA - R::kFracBits));
}

// Lossless widening: a compile error unless R holds every value of the source exactly.
template <typename R, typename RA, int FA, typename UA>
constexpr R widen(Fixed<RA, FA, UA> a) {
  static_assert(IsSame<typename R::UnitType, UA>::value, "widen keeps the unit");
  static_assert(R::kFracBits >= FA, "widen may not drop fraction bits");
  static_assert(IntTraits<typename R::RepType>::bits - R::kFracBits -
                        (IntTraits<typename R::RepType>::is_signed ? 1 : 0) >=
                    IntTraits<RA>::bits - FA - (IntTraits<RA>::is_signed ? 1 : 0),
                "widen may not drop integer range");
  static_assert(IntTraits<typename R::RepType>::is_signed || !IntTraits<RA>::is_signed,
                "widen may not drop the sign");
  return convert<R>(a);
}

// Reinterpret the unit explicitly (e.g. a gain-scaled error becoming a command).
template <typename R, typename RA, int FA, typename UA>
constexpr R unit_cast(Fixed<RA, FA, UA> a) {
  return R::from_raw(detail::shift_saturate<int64_t, typename R::RepType>(
      static_cast<int64_t>(a.raw()), FA - R::kFracBits));
}

// Absolute value, saturating (|min| becomes max).
template <typename RA, int FA, typename UA>
constexpr Fixed<RA, FA, UA> abs(Fixed<RA, FA, UA> a) {
  return detail::negative(a.raw()) ? -a : a;
}

template <typename T>
constexpr T clamp(T v, T lo, T hi) {
  return v < lo ? lo : hi < v ? hi : v;
}

}  // namespace tandem
