#include "tandem/leader/angles.hpp"

#include "tandem/leader/arith.hpp"
#include "tandem/leader/flash_table.hpp"

namespace tandem {
namespace leader {

Angle16 angle_from_mrad(int16_t mrad) {
  int32_t m = mrad;
  while (m > 6283)
    m -= 6283;
  while (m < -6283)
    m += 6283;
  return Angle16::from_raw(
      static_cast<uint16_t>(static_cast<uint32_t>(mulq(m, 341783, 15)) & 0xFFFFu));
}

int16_t steps_to_mrad(int32_t steps) {
  // 2 pi 1000 / 65536 = 0.0958738 ~ 12566 / 2^17 (relative error 3e-5); the product of a
  // 15-bit magnitude and 12566 fits 32 bits.
  return static_cast<int16_t>(mulq(steps, 12566, 17));
}

namespace {
// sin(i * 90 deg / 64) in Q14, i = 0..64, each interior entry raised by 0.6 sin(...) LSB
// (about half the sag of the chords), which minimises the maximum error of the linear
// interpolation below: 8.7e-5. Regenerated and checked by tests/leader (angles). The
// last entry repeats 16384 so that i + 1 never leaves the table.
const int16_t kQuarterSine[66] TANDEM_FLASH = {
    0,     402,   804,   1205,  1606,  2006,  2404,  2801,  3196,  3590,  3981,
    4370,  4756,  5140,  5520,  5897,  6270,  6640,  7005,  7367,  7724,  8076,
    8423,  8766,  9103,  9434,  9760,  10080, 10394, 10702, 11003, 11298, 11586,
    11866, 12140, 12407, 12665, 12917, 13160, 13396, 13623, 13843, 14054, 14256,
    14450, 14635, 14812, 14979, 15137, 15287, 15427, 15558, 15679, 15791, 15894,
    15986, 16070, 16143, 16207, 16261, 16306, 16340, 16365, 16380, 16384, 16384};
}  // namespace

const int16_t* quarter_sine_table() {
  return kQuarterSine;
}

int16_t sin_q14(Angle16 a) {
  // Fold to [-90, 90] deg: x in Q14, 16384 = 90 deg.
  int16_t x = a.signed_raw();
  if (x > 16384) {
    x = static_cast<int16_t>(32768 - x);
  } else if (x < -16384) {
    x = static_cast<int16_t>(-32768 - x);
  }
  const bool neg = x < 0;
  const uint16_t ax = static_cast<uint16_t>(neg ? -x : x);
  // 64 chords per quarter: the index is the high byte, the fraction the low byte.
  const uint8_t i = static_cast<uint8_t>(ax >> 8);
  const int16_t t0 = flash_i16(&kQuarterSine[i]);
  const int16_t t1 = flash_i16(&kQuarterSine[i + 1]);
  const int16_t y = static_cast<int16_t>(
      t0 + ((static_cast<int32_t>(t1 - t0) * static_cast<uint8_t>(ax & 0xFFu) + 128) >> 8));
  return neg ? static_cast<int16_t>(-y) : y;
}

}  // namespace leader
}  // namespace tandem
