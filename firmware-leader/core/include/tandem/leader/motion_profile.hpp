// A rest-to-rest move of length U along a path coordinate s, the building block of
// every figure: a sinusoidal-acceleration ramp up to the cruise speed V, a cruise at
// V, and the mirrored ramp down to rest. Acceleration is continuous (0 at both ends of
// each ramp) and peaks at A_eff <= the requested A:
//
//   ramp (0 <= tau <= Ta, x = tau/Ta):  s = V Ta/2 (x - sin(pi x)/pi)
//                                       s' = V/2 (1 - cos(pi x)),  s'' = A_eff sin(pi x)
//   Ta = pi V / (2 A),  A_eff = pi V / (2 Ta)
//   cruise:                             s = V Ta/2 + V (tau - Ta)
//   brake:                              mirror image of the ramp, ending at rest at U
//
// When U is too short to reach V, V is lowered to sqrt(2 A U / pi) (no cruise).
// Units: s in Q8 mm (MillimetresQ8 raw), time in microseconds, V in mm/s, A in mm/s^2.
#pragma once

#include <stdint.h>

namespace tandem {
namespace leader {

class MotionProfile {
 public:
  // Keeps V * pi/2 * 1e6 and V in Q8 mm per us (scaled 2^32) within 32 bits.
  static constexpr uint16_t kMaxSpeedMmS = 2700;

  // Plans a move of `length_q8` at peak speed `speed_mm_s` (1..kMaxSpeedMmS) with peak
  // acceleration at most `accel_mm_s2`. Returns false for a speed or acceleration out of
  // range, or a move longer than 2^31 us. A zero length gives a zero-duration move.
  bool plan(uint32_t length_q8, uint16_t speed_mm_s, uint16_t accel_mm_s2);
  // Rebuilds a planned profile from its speed, ramp and cruise times (what plan() chose):
  // two multiplications, no square root or division.
  void restore(uint16_t speed_mm_s, uint32_t ramp_us, uint32_t cruise_us);

  // s (Q8 mm) at time t_us from the start; after the end, at rest at length_q8().
  uint32_t at(uint32_t t_us) const;

  uint32_t duration_us() const { return duration_us_; }
  // Distance actually covered (Q8 mm): U up to rounding below 1 um.
  uint32_t length_q8() const { return length_q8_; }
  uint16_t peak_speed_mm_s() const { return speed_mm_s_; }
  // A_eff = pi V / (2 Ta) <= the requested acceleration (0 for a zero-length move).
  uint16_t peak_accel_mm_s2() const;
  uint32_t ramp_us() const { return ramp_us_; }
  uint32_t cruise_us() const { return cruise_us_; }

 private:
  uint32_t ramp(uint32_t tau_us) const;

  uint32_t ramp_us_ = 0;        // Ta
  uint32_t cruise_us_ = 0;      // Tc
  uint32_t ramp_len_q8_ = 0;    // V Ta / 2
  uint32_t cruise_len_q8_ = 0;  // V Tc
  uint32_t speed_q32_ = 0;      // V in Q8 mm per us, scaled by 2^32
  uint32_t duration_us_ = 0;    // 2 Ta + Tc
  uint32_t length_q8_ = 0;      // 2 V Ta / 2 + V Tc
  uint16_t speed_mm_s_ = 0;     // V
};

}  // namespace leader
}  // namespace tandem
