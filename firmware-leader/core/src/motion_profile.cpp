#include "tandem/leader/motion_profile.hpp"

#include "tandem/angle16.hpp"
#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"
#include "tandem/units.hpp"

namespace tandem {
namespace leader {

namespace {
// pi/2 * 1e6 (us per s), truncated: Ta_us = V * kHalfPiMega / A.
constexpr uint32_t kHalfPiMega = 1570796u;
// 2^40 / 1e6: V [mm/s] -> Q8 mm per us, scaled 2^32 (relative error 4e-7).
constexpr uint32_t kSpeedScale = 1099512u;
// 65536 / pi, rounded: sin(pi x)/pi in Q16 from sin in Q14 is sin * 20861 >> 14.
constexpr int32_t kInvPiQ16 = 20861;
}  // namespace

bool MotionProfile::plan(uint32_t length_q8, uint16_t speed_mm_s, uint16_t accel_mm_s2) {
  *this = MotionProfile();
  if (speed_mm_s == 0 || speed_mm_s > kMaxSpeedMmS || accel_mm_s2 == 0) return false;
  if (length_q8 == 0) return true;
  // Both ramps at full speed cover pi V^2 / (2 A); with less room, lower V to
  // sqrt(2 A U / pi) (pi/2 ~ 355/226).
  uint32_t v = speed_mm_s;
  const uint32_t length_mm = length_q8 >> 8;
  const uint32_t two_ramps_mm = v * v / accel_mm_s2 * 355u / 226u;
  if (two_ramps_mm > length_mm) {
    v = isqrt32(static_cast<uint32_t>(accel_mm_s2) * (length_q8 >> 4) / 355u * 226u / 16u);
    if (v == 0) v = 1;
    if (v > speed_mm_s) v = speed_mm_s;
  }
  const uint32_t ramp_us = v * kHalfPiMega / accel_mm_s2 + 1u;  // ceiling: A_eff <= A
  restore(static_cast<uint16_t>(v), ramp_us, 0);
  const uint32_t rest = length_q8 > 2 * ramp_len_q8_ ? length_q8 - 2 * ramp_len_q8_ : 0u;
  // Tc = rest / V: rest [Q8 mm] * 1e6 / (256 V) = rest * 15625 / (4 V), as a multiply by
  // 15625 * 2^14 / V (relative error below 1e-5; the distance covered is computed back
  // from Tc, so the profile stays exactly continuous).
  const uint32_t cruise_us = umul_shift(rest, (15625ul << 14) / v, 16);
  if (cruise_us > 0x7FFFFFFFu - 2u * ramp_us) return false;
  restore(static_cast<uint16_t>(v), ramp_us, cruise_us);
  return true;
}

uint16_t MotionProfile::peak_accel_mm_s2() const {
  return ramp_us_ == 0 ? 0 : static_cast<uint16_t>(speed_mm_s_ * kHalfPiMega / ramp_us_);
}

void MotionProfile::restore(uint16_t speed_mm_s, uint32_t ramp_us, uint32_t cruise_us) {
  speed_mm_s_ = speed_mm_s;
  speed_q32_ = speed_mm_s * kSpeedScale;
  ramp_us_ = ramp_us;
  cruise_us_ = cruise_us;
  ramp_len_q8_ = umul_shift(speed_q32_, ramp_us, 33);
  cruise_len_q8_ = umul_hi(speed_q32_, cruise_us);
  duration_us_ = 2 * ramp_us + cruise_us;
  length_q8_ = 2 * ramp_len_q8_ + cruise_len_q8_;
}

uint32_t MotionProfile::ramp(uint32_t tau_us) const {
  // x = tau / Ta in Q16; pi x as a binary angle (32768 = half a turn).
  const uint32_t x = frac16(tau_us, ramp_us_);
  const int32_t s = sin_q14(Angle16::from_raw(static_cast<uint16_t>(x >> 1)));  // Q14
  const int32_t f = static_cast<int32_t>(x) - mulq(s, kInvPiQ16, 14);           // Q16, [0, 65536]
  return umul_shift(ramp_len_q8_, static_cast<uint32_t>(f < 0 ? 0 : f), 16);
}

uint32_t MotionProfile::at(uint32_t t_us) const {
  if (t_us >= duration_us_) return length_q8_;
  if (t_us < ramp_us_) return ramp(t_us);
  const uint32_t tau = t_us - ramp_us_;
  if (tau < cruise_us_) return ramp_len_q8_ + umul_hi(speed_q32_, tau);
  // Brake: the ramp played backwards from the end.
  return length_q8_ - ramp(ramp_us_ - (tau - cruise_us_));
}

}  // namespace leader
}  // namespace tandem
