// Units as tag types and the named per-quantity fixed-point types used on the wire
// and in the fixed-point cores. A value's unit is part of its type, so adding mm to
// mm/s does not compile; the raw integer is reached only through raw() and from_raw().
#pragma once

#include <stdint.h>

#include "tandem/fixed.hpp"

namespace tandem {

namespace unit {
struct Millimetre {
  static const char* symbol() { return "mm"; }
};
struct MillimetrePerSecond {
  static const char* symbol() { return "mm/s"; }
};
struct MillimetrePerSecond2 {
  static const char* symbol() { return "mm/s^2"; }
};
struct Milliradian {
  static const char* symbol() { return "mrad"; }
};
struct MilliradianPerSecond {
  static const char* symbol() { return "mrad/s"; }
};
struct Microsecond {
  static const char* symbol() { return "us"; }
};
struct Millisecond {
  static const char* symbol() { return "ms"; }
};
struct Percent {
  static const char* symbol() { return "%"; }
};
// A PCMD-style command: a fraction of the drone's configured maximum
// (control:euler_angle_max for roll/pitch, control_vz_max for gaz, control_yaw for yaw).
struct FractionOfMax {
  static const char* symbol() { return "fraction of max"; }
};
}  // namespace unit

// Wire and core quantity types. The suffix gives the storage width.
using Millimetres16 = Fixed<int16_t, 0, unit::Millimetre>;         // +-32.767 m
using Millimetres32 = Fixed<int32_t, 0, unit::Millimetre>;         // +-2147 km
using MillimetresQ8 = Fixed<int32_t, 8, unit::Millimetre>;         // Q23.8 mm, odometry sums
using MmPerS16 = Fixed<int16_t, 0, unit::MillimetrePerSecond>;     // +-32.767 m/s
using MmPerS2_16 = Fixed<int16_t, 0, unit::MillimetrePerSecond2>;  // +-32.767 m/s^2
using Milliradians16 = Fixed<int16_t, 0, unit::Milliradian>;       // +-32.767 rad
using MradPerS16 = Fixed<int16_t, 0, unit::MilliradianPerSecond>;  // +-32.767 rad/s
using Microseconds32 = Fixed<uint32_t, 0, unit::Microsecond>;      // wraps after 71.6 min
using Milliseconds32 = Fixed<uint32_t, 0, unit::Millisecond>;      // wraps after 49.7 days
using Milliseconds16 = Fixed<uint16_t, 0, unit::Millisecond>;      // up to 65.535 s
using Percent8 = Fixed<uint8_t, 0, unit::Percent>;                 // 0..100 used
using CmdFraction = Fixed<int16_t, 15, unit::FractionOfMax>;       // Q1.15, [-1, 1)
using Gain16 = Fixed<int16_t, 8, unit::None>;                      // Q7.8 dimensionless gain

}  // namespace tandem
