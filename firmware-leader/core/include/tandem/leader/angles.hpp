// Headings on the leader: NavState and parameters carry milliradians, the maths uses
// binary angles (Angle16, 65536 per turn) whose arithmetic wraps by construction.
#pragma once

#include <stdint.h>

#include "tandem/angle16.hpp"
#include "tandem/units.hpp"

namespace tandem {
namespace leader {

// Any int16 milliradian value as a binary angle (wraps modulo 2 pi). 32-bit only:
// 65536 / 6283.185 ~ 341783 / 2^15 (relative error 1e-6).
Angle16 angle_from_mrad(int16_t mrad);
// A signed binary-angle difference (steps, |steps| <= 32768) in milliradians.
int16_t steps_to_mrad(int32_t steps);

// sin and cos in Q14 (16384 = 1): the project's one fixed-point sine. A 65-entry
// quarter-wave table in flash with linear interpolation (a byte shift), about 130 cycles
// on the AVR (a 7th-order polynomial took 1800). Max error 8.7e-5 against double over
// every binary angle (asserted by tests/leader); sin(90 deg) = 1 exactly.
int16_t sin_q14(Angle16 a);
// The table itself (66 entries, in flash on the AVR), for its test.
const int16_t* quarter_sine_table();
inline int16_t cos_q14(Angle16 a) {
  return sin_q14(a + Angle16::from_turns<1, 4>());
}

}  // namespace leader
}  // namespace tandem
