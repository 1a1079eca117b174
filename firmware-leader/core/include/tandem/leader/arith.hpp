// Integer helpers for the leader's fixed-point maths. On an 8-bit AVR every inlined
// 32-bit multiply-round-shift costs tens of bytes, so these are out of line (one copy
// each) and 32-bit wherever the operands allow; the one 64-bit helper is a widening
// multiply (no 64-bit division anywhere in the firmware).
#pragma once

#include <stdint.h>

namespace tandem {
namespace leader {

// round(v / 2^s), ties away from zero, s in [1, 31].
int32_t rshift(int32_t v, uint8_t s);
// round(a * b / 2^s); the product a * b must fit 32 bits signed.
int32_t mulq(int32_t a, int32_t b, uint8_t s);
// floor(a * b / 2^s) with a 64-bit product, s in [0, 63]; saturates to 32 bits.
uint32_t umul_shift(uint32_t a, uint32_t b, uint8_t s);
// floor(a * b / 2^32): the high word of the product, no shift loop (the hot path's case).
uint32_t umul_hi(uint32_t a, uint32_t b);
// floor(num * 2^bits / den) for num <= den < 2^31 (2^bits when num == den; bits <= 32,
// the result saturates at 2^32 - 1), bit-serial: `bits` compare-and-subtract steps, no
// division routine.
uint32_t frac(uint32_t num, uint32_t den, uint8_t bits);
inline uint32_t frac16(uint32_t num, uint32_t den) {
  return frac(num, den, 16);
}
// floor(v / 2^14 + 1/2) for |v| < 2^29 (the result then fits int16), as the high word of
// 4 (v + 2^13): a word move on the AVR, where -Os makes a shift by 14 a 14-step loop.
// Unsigned, so the compiler cannot fold it back into that shift. For Q14 products.
int16_t q14(int32_t v);
// round(a * b / 2^7) for 16-bit operands (figure coordinates: mm * Q14 -> Q8 mm), with
// a byte shift: -Os makes a shift by 7 a loop on the AVR.
int32_t mul_q7(int16_t a, int16_t b);

// floor(sqrt(v)), exact: digit by digit, shifts and adds only (no division).
uint16_t isqrt32(uint32_t v);

// Clamp to [-limit, limit], limit >= 0.
int32_t clamp_abs(int32_t v, int32_t limit);
// Saturate to int16.
int16_t sat16(int32_t v);

}  // namespace leader
}  // namespace tandem
