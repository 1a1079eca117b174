#include "tandem/leader/arith.hpp"

namespace tandem {
namespace leader {

int32_t rshift(int32_t v, uint8_t s) {
  // Shift magnitudes only: no implementation-defined shift of a negative value. The
  // rounding bit is added after s - 1 steps ((m >> (s-1)) + 1) >> 1, which equals
  // (m + 2^(s-1)) >> s without a loop to build 2^(s-1); whole bytes go first, since on
  // the AVR a variable shift is a loop of one-bit steps.
  const bool neg = v < 0;
  uint32_t m = neg ? static_cast<uint32_t>(-(v + 1)) + 1u : static_cast<uint32_t>(v);
  uint8_t k = static_cast<uint8_t>(s - 1);
  if (k >= 16) {
    m >>= 16;
    k = static_cast<uint8_t>(k - 16);
  }
  if (k >= 8) {
    m >>= 8;
    k = static_cast<uint8_t>(k - 8);
  }
  m = ((m >> k) + 1u) >> 1;
  return neg ? -static_cast<int32_t>(m) : static_cast<int32_t>(m);
}

int32_t mulq(int32_t a, int32_t b, uint8_t s) {
  return rshift(a * b, s);
}

uint32_t umul_shift(uint32_t a, uint32_t b, uint8_t s) {
  const uint64_t r = (static_cast<uint64_t>(a) * b) >> s;
  return r > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<uint32_t>(r);
}

uint32_t umul_hi(uint32_t a, uint32_t b) {
  return static_cast<uint32_t>((static_cast<uint64_t>(a) * b) >> 32);
}

uint32_t frac(uint32_t num, uint32_t den, uint8_t bits) {
  if (num >= den) return bits >= 32 ? 0xFFFFFFFFu : 1ul << bits;
  uint32_t q = 0;
  for (uint8_t i = 0; i < bits; ++i) {
    num <<= 1;  // num < den < 2^31: no overflow
    q <<= 1;
    if (num >= den) {
      num -= den;
      q |= 1u;
    }
  }
  return q;
}

int16_t q14(int32_t v) {
  const uint32_t u = static_cast<uint32_t>(v + 8192) << 2;
  return static_cast<int16_t>(static_cast<uint16_t>(u >> 16));
}

int32_t mul_q7(int16_t a, int16_t b) {
  // (2 p + 2^7) >> 8: an arithmetic shift by 8 is a byte move (GCC shifts signed values
  // arithmetically). |2 p| < 2^31 for 16-bit operands.
  return (2 * (static_cast<int32_t>(a) * b) + 128) >> 8;
}

uint16_t isqrt32(uint32_t v) {
  uint32_t root = 0;
  uint32_t bit = 1ul << 30;
  while (bit > v)
    bit >>= 2;
  while (bit != 0) {
    if (v >= root + bit) {
      v -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint16_t>(root);
}

int32_t clamp_abs(int32_t v, int32_t limit) {
  return v > limit ? limit : v < -limit ? -limit : v;
}

int16_t sat16(int32_t v) {
  return static_cast<int16_t>(clamp_abs(v, 32767));
}

}  // namespace leader
}  // namespace tandem
