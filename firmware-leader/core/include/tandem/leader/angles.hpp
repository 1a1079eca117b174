// Headings on the leader: NavState and parameters carry milliradians, the maths uses
// binary angles (Angle16, 65536 per turn) whose arithmetic wraps by construction.
#pragma once

#include <stdint.h>

#include "tandem/fixmath.hpp"

namespace tandem {
namespace leader {

// Any int16 milliradian value as a binary angle (wraps modulo 2 pi). 32-bit only:
// 65536 / 6283.185 ~ 341783 / 2^15 (relative error 1e-6).
Angle16 angle_from_mrad(int16_t mrad);
// A signed binary-angle difference (steps, |steps| <= 32768) in milliradians.
int16_t steps_to_mrad(int32_t steps);

}  // namespace leader
}  // namespace tandem
