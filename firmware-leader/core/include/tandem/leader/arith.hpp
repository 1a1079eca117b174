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
// floor(num * 65536 / den) for num <= den < 2^31 (65536 when num == den), bit-serial:
// 16 compare-and-subtract steps, no division routine.
uint32_t frac16(uint32_t num, uint32_t den);

// Clamp to [-limit, limit], limit >= 0.
int32_t clamp_abs(int32_t v, int32_t limit);
// Saturate to int16.
int16_t sat16(int32_t v);

}  // namespace leader
}  // namespace tandem
