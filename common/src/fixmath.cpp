// Integer maths; coefficients are minimax fits quantised to integers and then tuned
// against double over every input (sin) or a dense grid (atan). See fixmath.hpp.
#include "tandem/fixmath.hpp"

namespace tandem {

namespace {

// v / 2^s rounded to nearest, ties away from zero, for s >= 1.
inline int32_t rs32(int32_t v, int s) {
  return round_shift<int32_t>(v, s);
}

// sin(pi/2 * x) = x * (A1 + A3 x^2 + A5 x^4 + A7 x^6), x in Q15; A* in Q15, sum exactly 1.
constexpr int32_t kSinA1 = 51473;
constexpr int32_t kSinA3 = -21167;
constexpr int32_t kSinA5 = 2602;
constexpr int32_t kSinA7 = -140;
static_assert(kSinA1 + kSinA3 + kSinA5 + kSinA7 == 32768, "sin(90 deg) must be exactly 1");

// atan(z) in binary-angle steps * 4 = z * (B1 + B3 z^2 + ... + B9 z^8), z in Q15 on [0, 1].
constexpr int32_t kAtanB[5] = {41715, -13781, 7518, -3553, 870};

// atan(z) for z in [0, 32768] (Q15), result in binary-angle steps [0, 8192].
int32_t atan_unit(int32_t z) {
  const int32_t z2 = rs32(z * z, 15);
  int32_t p = kAtanB[4];
  p = kAtanB[3] + rs32(p * z2, 15);
  p = kAtanB[2] + rs32(p * z2, 15);
  p = kAtanB[1] + rs32(p * z2, 15);
  p = kAtanB[0] + rs32(p * z2, 15);
  return rs32(p * z, 17);
}

}  // namespace

Angle16 Angle16::from_mrad(int32_t mrad) {
  // Reduce by whole turns of 6283 mrad first so the scaling product fits 32 bits;
  // division and remainder cannot overflow, unlike mrad - turns * 6283 near INT32_MAX.
  int32_t turns = mrad / 6283;
  int32_t rest_mrad = mrad % 6283;
  if (rest_mrad > 3141) {
    rest_mrad -= 6283;
    ++turns;
  } else if (rest_mrad < -3141) {
    rest_mrad += 6283;
    --turns;
  }
  // 65536 / 6283.185307 = 10.4303784 ~ 341783 / 2^15 (relative error 1e-6).
  int32_t steps = rs32(rest_mrad * 341783, 15);
  // Each 6283 mrad "turn" is 0.185307 mrad short of a real turn: 1.932823994 steps.
  if (turns != 0) {
    steps -= static_cast<int32_t>(
        round_div<int64_t>(static_cast<int64_t>(turns) * 1932823994LL, 1000000000LL));
  }
  return Angle16(static_cast<uint16_t>(static_cast<uint32_t>(steps) & 0xFFFFu));
}

Milliradians16 Angle16::to_mrad() const {
  // 2 pi 1000 / 65536 = 0.0958738 ~ 100531 / 2^20; |s| * 100531 fits 32 bits unsigned.
  const int32_t s = signed_raw();
  const uint32_t mag = static_cast<uint32_t>(s < 0 ? -s : s) * 100531ul;
  const int32_t r = static_cast<int32_t>((mag + (1ul << 19)) >> 20);
  return Milliradians16::from_raw(static_cast<int16_t>(s < 0 ? -r : r));
}

Q2_14 sin(Angle16 a) {
  int32_t s = a.signed_raw();  // [-32768, 32767], 16384 = 90 deg
  if (s > 16384) {
    s = 32768 - s;  // sin(pi - a) = sin(a)
  } else if (s < -16384) {
    s = -32768 - s;
  }
  const int32_t x = s * 2;  // Q15, [-32768, 32768]
  const int32_t x2 = rs32(x * x, 15);
  int32_t p = kSinA7;
  p = kSinA5 + rs32(p * x2, 15);
  p = kSinA3 + rs32(p * x2, 15);
  p = kSinA1 + rs32(p * x2, 15);
  return Q2_14::from_raw(static_cast<int16_t>(rs32(p * x, 16)));
}

Angle16 atan2(int32_t y, int32_t x) {
  // Magnitudes as unsigned so |INT32_MIN| is representable.
  uint32_t ax = x < 0 ? 0u - static_cast<uint32_t>(x) : static_cast<uint32_t>(x);
  uint32_t ay = y < 0 ? 0u - static_cast<uint32_t>(y) : static_cast<uint32_t>(y);
  if (ax == 0 && ay == 0) return Angle16();
  // Scale both down to 16 bits so the Q15 ratio fits a 32-bit division.
  while ((ax | ay) >= 65536u) {
    ax >>= 1;
    ay >>= 1;
  }
  int32_t t;
  if (ax >= ay) {
    const int32_t z = static_cast<int32_t>(((ay << 15) + ax / 2) / ax);
    t = atan_unit(z);
  } else {
    const int32_t z = static_cast<int32_t>(((ax << 15) + ay / 2) / ay);
    t = 16384 - atan_unit(z);
  }
  if (x < 0) t = 32768 - t;
  if (y < 0) t = -t;
  return Angle16::from_raw(static_cast<uint16_t>(static_cast<uint32_t>(t) & 0xFFFFu));
}

namespace {
// floor(sqrt(v)) by the digit-by-digit method: shifts and adds only, one iteration
// per result bit.
template <typename U>
U isqrt_digits(U v) {
  U root = 0;
  U bit = static_cast<U>(static_cast<U>(1) << (IntTraits<U>::bits - 2));
  while (bit > v)
    bit >>= 2;
  while (bit != 0) {
    if (v >= root + bit) {
      v = static_cast<U>(v - (root + bit));
      root = static_cast<U>((root >> 1) + bit);
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}
}  // namespace

uint16_t isqrt32(uint32_t v) {
  return static_cast<uint16_t>(isqrt_digits<uint32_t>(v));
}

uint32_t isqrt64(uint64_t v) {
  return static_cast<uint32_t>(isqrt_digits<uint64_t>(v));
}

uint32_t hypot_floor(int32_t x, int32_t y) {
  const int64_t xx = static_cast<int64_t>(x) * x;
  const int64_t yy = static_cast<int64_t>(y) * y;
  const uint64_t sum = static_cast<uint64_t>(xx) + static_cast<uint64_t>(yy);
  // Small vectors (the common case on the AVR) take the cheap 32-bit path.
  return sum <= 0xFFFFFFFFull ? isqrt32(static_cast<uint32_t>(sum)) : isqrt64(sum);
}

Milliradians16 wrap_mrad(int32_t mrad) {
  // Work in nanoradians: 2 pi = 6283185307.18 nrad, rounded to 6283185307 (0.18 nrad
  // per turn: 0.06 mrad after the 341800 turns of INT32_MAX mrad).
  const int64_t nrad = static_cast<int64_t>(mrad) * 1000000;
  const int64_t kTwoPiNrad = 6283185307LL;
  const int64_t turns = round_div<int64_t>(nrad, kTwoPiNrad);
  const int64_t rest = nrad - turns * kTwoPiNrad;  // [-pi, pi] in nrad
  return Milliradians16::from_raw(static_cast<int16_t>(round_div<int64_t>(rest, 1000000)));
}

}  // namespace tandem
