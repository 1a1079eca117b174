#include "tandem/leader/controller.hpp"

#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"
#include "tandem/leader/flash_table.hpp"

namespace tandem {
namespace leader {

namespace {

// Errors beyond these saturate every output anyway (e.g. 3 m * 1.5/s^2 is twice the
// drone's full tilt); the bounds keep the Q10 sums and Q14 rotations within 2^29.
constexpr int32_t kErrorLimitMm = 3000;
constexpr int32_t kAccelLimitMmS2 = 16000;
// Q-format fraction bits: positions are Q8 mm (MillimetresQ8), gains Q10, the command
// scale per[] makes Q15 from value * per >> kPerFrac.
constexpr uint8_t kPosFrac = 8;
constexpr uint8_t kGainFrac = 10;
constexpr uint8_t kPerFrac = 8;
constexpr uint8_t kIntFrac = 16;  // the integral: Q16 mm/s^2

// The parameters each ControlScale entry comes from, in its order.
const uint8_t kGainParams[ControlScale::kGains] TANDEM_FLASH = {
    static_cast<uint8_t>(ParamId::PosKpMmS2PerM),   static_cast<uint8_t>(ParamId::PosKdMmS2PerMS),
    static_cast<uint8_t>(ParamId::FfDragMmS2PerMS), static_cast<uint8_t>(ParamId::YawKpMradSPerRad),
    static_cast<uint8_t>(ParamId::AltKpMmSPerM),    static_cast<uint8_t>(ParamId::PosKiMmS3PerM)};
const uint8_t kFullScaleParams[ControlScale::kAxes] TANDEM_FLASH = {
    static_cast<uint8_t>(ParamId::EulerAngleMaxMrad),
    static_cast<uint8_t>(ParamId::YawRateMaxMradS), static_cast<uint8_t>(ParamId::VzMaxMmS)};
const uint8_t kLimitParams[ControlScale::kAxes] TANDEM_FLASH = {
    static_cast<uint8_t>(ParamId::TiltLimitPct), static_cast<uint8_t>(ParamId::YawLimitPct),
    static_cast<uint8_t>(ParamId::GazLimitPct)};

// A Q15 command for `axis`: value * per >> kPerFrac, clamped to its limit (|value| <= 2^15 and
// per <= 2^16 keep the product within 32 bits).
CmdFraction command(int32_t value, const ControlScale& k, uint8_t axis) {
  return CmdFraction::from_raw(static_cast<int16_t>(
      clamp_abs(rshift(clamp_abs(value, 32767) * k.per[axis], kPerFrac), k.limit_q15[axis])));
}

int16_t error_mm(int32_t error_mm_q8) {
  return static_cast<int16_t>(clamp_abs(rshift(error_mm_q8, kPosFrac), kErrorLimitMm));
}

// World-frame acceleration command for one axis, mm/s^2 (|i| <= 2000 mm/s^2).
int32_t axis(int16_t e_mm, int16_t v_sp_mm_s, int16_t v_mm_s, int16_t a_sp_mm_s2,
             int32_t i_mm_s2_q16, const ControlScale& k) {
  const int16_t ev_mm_s =
      static_cast<int16_t>(clamp_abs(static_cast<int32_t>(v_sp_mm_s) - v_mm_s, kErrorLimitMm));
  const int16_t vf_mm_s = static_cast<int16_t>(clamp_abs(v_sp_mm_s, kErrorLimitMm));
  // PD + drag feed-forward (Q10 gains: 16 x 16-bit products) + accel feed-forward.
  const int32_t sum = static_cast<int32_t>(k.gain_q10[ControlScale::kKp]) * e_mm +
                      static_cast<int32_t>(k.gain_q10[ControlScale::kKd]) * ev_mm_s +
                      static_cast<int32_t>(k.gain_q10[ControlScale::kFf]) * vf_mm_s;
  return clamp_abs(rshift(sum, kGainFrac) + a_sp_mm_s2 + rshift(i_mm_s2_q16, kIntFrac),
                   kAccelLimitMmS2);
}

// I += Ki e dt: Q10 gain * mm >> 10 is mm/s^3 (|.| <= 5120 * 3000 / 1024 = 15000), times
// Q16 s (<= 32768) stays within 2^29; the sum is clamped to the limit (<= 2000 << 16).
void integrate(int32_t* i_mm_s2_q16, int16_t e_mm, uint16_t dt_q16, const ControlScale& k) {
  const int32_t rate_mm_s3 =
      rshift(static_cast<int32_t>(k.gain_q10[ControlScale::kKi]) * e_mm, kGainFrac);
  *i_mm_s2_q16 = clamp_abs(*i_mm_s2_q16 + rate_mm_s3 * dt_q16, k.i_limit_mm_s2_q16);
}

bool saturated(CmdFraction c, const ControlScale& k) {
  const int16_t limit = k.limit_q15[ControlScale::kTilt];
  return c.raw() >= limit || c.raw() <= -limit;
}

uint32_t param_u32(const Params& p, const uint8_t* table, uint8_t i) {
  return static_cast<uint32_t>(p[static_cast<ParamId>(flash_u8(&table[i]))]);
}

}  // namespace

ControlScale control_scale(const Params& p) {
  ControlScale k;
  // Every parameter here is positive (params.hpp ranges): unsigned arithmetic.
  for (uint8_t i = 0; i < ControlScale::kGains; ++i)
    k.gain_q10[i] = static_cast<int16_t>((param_u32(p, kGainParams, i) * 1024u + 500u) / 1000u);
  for (uint8_t i = 0; i < ControlScale::kAxes; ++i) {
    uint32_t full = param_u32(p, kFullScaleParams, i);
    // Full tilt as acceleration: g * euler_angle_max (small angle: tan(12 deg) is 1.5 %
    // above 12 deg in radians); 9.807 = 20085 / 2^11.
    if (i == ControlScale::kTilt) full = (full * 20085u + 1024u) >> 11;
    k.per[i] = static_cast<int32_t>((1ul << 23) / full);
    k.limit_q15[i] = static_cast<int16_t>(
        clamp_abs(static_cast<int32_t>(param_u32(p, kLimitParams, i) * 32768u / 100u), 32767));
  }
  k.i_limit_mm_s2_q16 = static_cast<int32_t>(p[ParamId::PosILimitMmS2]) << kIntFrac;
  return k;
}

ControlOutput control(const Setpoint& sp, const Estimate& est, const ControlScale& k,
                      ControlIntegral* integral, uint16_t dt_q16) {
  const int16_t ex_mm = error_mm(sp.x.raw() - est.x.raw());
  const int16_t ey_mm = error_mm(sp.y.raw() - est.y.raw());
  int32_t* i = integral ? integral->accel_mm_s2_q16 : nullptr;
  const int32_t ax = axis(ex_mm, sp.vx.raw(), est.vx.raw(), sp.ax.raw(), i ? i[0] : 0, k);
  const int32_t ay = axis(ey_mm, sp.vy.raw(), est.vy.raw(), sp.ay.raw(), i ? i[1] : 0, k);
  // World -> body (|a| <= 16000 and Q14 trig: the sums stay below 2^29).
  const int16_t c = cos_q14(est.yaw);
  const int16_t s = sin_q14(est.yaw);
  ControlOutput out;
  out.pitch = command(-q14(ax * c + ay * s), k, ControlScale::kTilt);
  out.roll = command(q14(ay * c - ax * s), k, ControlScale::kTilt);
  // Anti-windup: no integration while the tilt is at its limit.
  if (i && !saturated(out.pitch, k) && !saturated(out.roll, k)) {
    integrate(&i[0], ex_mm, dt_q16, k);
    integrate(&i[1], ey_mm, dt_q16, k);
  }
  // Yaw: the shortest turn to the setpoint (|error| <= 3142 mrad).
  const int16_t yaw_err_mrad = steps_to_mrad(shortest_turn(est.yaw, sp.yaw));
  out.yaw_rate = command(
      sp.yaw_rate.raw() +
          rshift(static_cast<int32_t>(k.gain_q10[ControlScale::kYaw]) * yaw_err_mrad, kGainFrac),
      k, ControlScale::kYawRate);
  // Altitude hold: a vertical-speed command.
  const int16_t alt_err_mm = static_cast<int16_t>(
      clamp_abs(static_cast<int32_t>(sp.alt.raw()) - est.alt.raw(), kErrorLimitMm));
  out.gaz =
      command(rshift(static_cast<int32_t>(k.gain_q10[ControlScale::kAlt]) * alt_err_mm, kGainFrac),
              k, ControlScale::kGaz);
  return out;
}

}  // namespace leader
}  // namespace tandem
