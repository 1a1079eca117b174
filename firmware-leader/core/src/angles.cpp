#include "tandem/leader/angles.hpp"

#include "tandem/leader/arith.hpp"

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

}  // namespace leader
}  // namespace tandem
