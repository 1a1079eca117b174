#include "tandem/leader/arith.hpp"

namespace tandem {
namespace leader {

int32_t rshift(int32_t v, uint8_t s) {
  // Shift magnitudes only: no implementation-defined shift of a negative value.
  const uint32_t half = 1ul << (s - 1);
  if (v < 0) return -static_cast<int32_t>((static_cast<uint32_t>(-(v + 1)) + 1u + half) >> s);
  return static_cast<int32_t>((static_cast<uint32_t>(v) + half) >> s);
}

int32_t mulq(int32_t a, int32_t b, uint8_t s) {
  return rshift(a * b, s);
}

uint32_t umul_shift(uint32_t a, uint32_t b, uint8_t s) {
  const uint64_t r = (static_cast<uint64_t>(a) * b) >> s;
  return r > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<uint32_t>(r);
}

uint32_t frac16(uint32_t num, uint32_t den) {
  if (num >= den) return 65536u;
  uint32_t q = 0;
  for (uint8_t i = 0; i < 16; ++i) {
    num <<= 1;  // num < den < 2^31: no overflow
    q <<= 1;
    if (num >= den) {
      num -= den;
      q |= 1u;
    }
  }
  return q;
}

int32_t clamp_abs(int32_t v, int32_t limit) {
  return v > limit ? limit : v < -limit ? -limit : v;
}

int16_t sat16(int32_t v) {
  return static_cast<int16_t>(clamp_abs(v, 32767));
}

}  // namespace leader
}  // namespace tandem
