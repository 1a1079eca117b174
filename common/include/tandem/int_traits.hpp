// Hand-rolled integer traits for freestanding C++14: avr-g++ 5.4 has no <type_traits>
// or <limits>, and on the AVR `int` is 16 bits, so every width is spelled out.
#pragma once

#include <stdint.h>

namespace tandem {

template <typename T>
struct IntTraits;  // only the fixed-width integers below are supported

#define TANDEM_INT_TRAITS(T, MIN, MAX, BITS, SIGNED, WIDER) \
  template <>                                               \
  struct IntTraits<T> {                                     \
    static constexpr T min = MIN;                           \
    static constexpr T max = MAX;                           \
    static constexpr int bits = BITS;                       \
    static constexpr bool is_signed = SIGNED;               \
    using Wider = WIDER;                                    \
  };

TANDEM_INT_TRAITS(int8_t, INT8_MIN, INT8_MAX, 8, true, int16_t)
TANDEM_INT_TRAITS(uint8_t, 0, UINT8_MAX, 8, false, uint16_t)
TANDEM_INT_TRAITS(int16_t, INT16_MIN, INT16_MAX, 16, true, int32_t)
TANDEM_INT_TRAITS(uint16_t, 0, UINT16_MAX, 16, false, uint32_t)
TANDEM_INT_TRAITS(int32_t, INT32_MIN, INT32_MAX, 32, true, int64_t)
TANDEM_INT_TRAITS(uint32_t, 0, UINT32_MAX, 32, false, uint64_t)
TANDEM_INT_TRAITS(int64_t, INT64_MIN, INT64_MAX, 64, true, void)
TANDEM_INT_TRAITS(uint64_t, 0, UINT64_MAX, 64, false, void)
#undef TANDEM_INT_TRAITS

template <bool B, typename T = void>
struct EnableIf {};
template <typename T>
struct EnableIf<true, T> {
  using type = T;
};

template <typename A, typename B>
struct IsSame {
  static constexpr bool value = false;
};
template <typename A>
struct IsSame<A, A> {
  static constexpr bool value = true;
};

// Clamp a wide intermediate into T's range (saturation, never wrap-around UB).
template <typename T, typename W>
constexpr T saturate(W v) {
  return v > static_cast<W>(IntTraits<T>::max)   ? IntTraits<T>::max
         : v < static_cast<W>(IntTraits<T>::min) ? IntTraits<T>::min
                                                 : static_cast<T>(v);
}

namespace detail {
// Sign test that does not trip -Wtype-limits on unsigned instantiations.
template <typename W>
constexpr bool negative(W v, typename EnableIf<IntTraits<W>::is_signed, int>::type = 0) {
  return v < 0;
}
template <typename W>
constexpr bool negative(W, typename EnableIf<!IntTraits<W>::is_signed, long>::type = 0) {
  return false;
}
}  // namespace detail

// Round-to-nearest, ties away from zero, of v / 2^shift for shift >= 1. Callers pass
// a wide intermediate with headroom (|v| + 2^(shift-1) must fit W), so neither -v nor
// the rounding add can overflow. Only non-negative values are shifted, so no
// implementation-defined signed shift is involved.
template <typename W>
constexpr W round_shift(W v, int shift) {
  return detail::negative(v)
             ? static_cast<W>(-static_cast<W>(
                   (static_cast<W>(-v) + (static_cast<W>(1) << (shift - 1))) >> shift))
             : static_cast<W>((v + (static_cast<W>(1) << (shift - 1))) >> shift);
}

// Round-to-nearest, ties away from zero, of n / d for d > 0, for every n (no overflow:
// the remainder is compared with what is left of d instead of adding d/2 to n).
template <typename W>
constexpr W round_div(W n, W d) {
  return detail::negative(n)
             ? static_cast<W>(n / d -
                              (static_cast<W>(-(n % d)) >= static_cast<W>(d + (n % d)) ? 1 : 0))
             : static_cast<W>(n / d + (static_cast<W>(n % d) >= static_cast<W>(d - n % d) ? 1 : 0));
}

}  // namespace tandem
