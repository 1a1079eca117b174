#include "tandem/leader/controller.hpp"

#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"

namespace tandem {
namespace leader {

namespace {

// Standard gravity in mm/s^2.
constexpr int32_t kGravityMmS2 = 9807;
// Position errors beyond this (mm) saturate the P term (keeps 32-bit products in range).
constexpr int32_t kErrorLimitMm = 30000;

// value / full_scale as a Q15 command, clamped to limit_pct % of full scale.
CmdFraction command(int32_t value, int16_t full_scale, int16_t limit_pct) {
  const int32_t q15 = clamp_abs(value, 65000) * 32768 / full_scale;
  return CmdFraction::from_raw(
      static_cast<int16_t>(clamp_abs(q15, static_cast<int32_t>(limit_pct) * 32767 / 100)));
}

// World-frame acceleration command for one axis, mm/s^2.
int32_t axis(int32_t error_q8, int16_t v_sp, int16_t v, int16_t a_sp, const Params& p) {
  // int16 operands: 16x16 -> 32-bit products are cheap on the AVR.
  const int16_t e = static_cast<int16_t>(clamp_abs(rshift(error_q8, 8), kErrorLimitMm));  // mm
  const int16_t ev = sat16(static_cast<int32_t>(v_sp) - v);                               // mm/s
  // PD + drag feed-forward (gains per m and per m/s: / 1000) + accel feed-forward.
  return clamp_abs(
      (static_cast<int32_t>(p[ParamId::PosKp]) * e + static_cast<int32_t>(p[ParamId::PosKd]) * ev +
       static_cast<int32_t>(p[ParamId::FfDrag]) * v_sp) /
              1000 +
          a_sp,
      30000);
}

}  // namespace

ControlOutput control(const Setpoint& sp, const Estimate& est, const Params& p) {
  // Full tilt as acceleration: g * euler_angle_max (small angle: tan(12 deg) is 1.5 %
  // above 12 deg in radians).
  const int16_t a_full = static_cast<int16_t>(kGravityMmS2 * p[ParamId::EulerAngleMaxMrad] / 1000);
  const int16_t tilt_pct = p[ParamId::TiltLimitPct];
  const int32_t ax = axis(sp.x.raw() - est.x.raw(), sp.vx.raw(), est.vx.raw(), sp.ax.raw(), p);
  const int32_t ay = axis(sp.y.raw() - est.y.raw(), sp.vy.raw(), est.vy.raw(), sp.ay.raw(), p);

  // World -> body (|a| <= 30000 and Q14 trig: the sums fit 32 bits).
  const int16_t c = cos(est.yaw).raw();
  const int16_t s = sin(est.yaw).raw();
  const int32_t a_fwd = rshift(ax * c + ay * s, 14);
  const int32_t a_right = rshift(ay * c - ax * s, 14);

  ControlOutput out;
  out.pitch = command(-a_fwd, a_full, tilt_pct);
  out.roll = command(a_right, a_full, tilt_pct);
  // Yaw: the shortest turn to the setpoint.
  const int32_t yaw_err_mrad = steps_to_mrad(shortest_turn(est.yaw, sp.yaw));
  out.yaw_rate = command(sp.yaw_rate.raw() + p[ParamId::YawKp] * yaw_err_mrad / 1000,
                         p[ParamId::YawRateMaxMradS], p[ParamId::YawLimitPct]);
  // Altitude hold: a vertical-speed command.
  out.gaz = command(static_cast<int32_t>(p[ParamId::AltKp]) * (sp.alt.raw() - est.alt.raw()) / 1000,
                    p[ParamId::VzMaxMmS], p[ParamId::GazLimitPct]);
  return out;
}

}  // namespace leader
}  // namespace tandem
