#include "tandem/ardrone/navstate_conversion.hpp"

#include <cmath>
#include <numbers>

namespace tandem::ardrone {

namespace {
constexpr double kMradPerMdeg = std::numbers::pi / 180.0;

int16_t saturate_round(double v) {
  if (v >= 32767.0) return 32767;
  if (v <= -32768.0) return -32768;
  return static_cast<int16_t>(std::lround(v));
}

// Millidegrees to milliradians, wrapped into [-pi, pi).
int16_t angle_mrad(float mdeg, bool wrap) {
  double r = mdeg * kMradPerMdeg;
  if (wrap) {
    r = std::remainder(r, 2000.0 * std::numbers::pi);
    if (r >= 3141.5) r -= 2000.0 * std::numbers::pi;
  }
  return saturate_round(r);
}
}  // namespace

msg::NavFlags nav_flags_from_state(uint32_t s) {
  using F = msg::NavFlags;
  F f;
  f.set(F::kFlying, (s & state::kFlying) != 0);
  f.set(F::kEmergency, (s & state::kEmergency) != 0);
  f.set(F::kLowBattery, (s & state::kLowBattery) != 0);
  f.set(F::kComWatchdog, (s & state::kComWatchdog) != 0);
  f.set(F::kComLost, (s & state::kComLost) != 0);
  f.set(F::kMotorsProblem, (s & state::kMotorsProblem) != 0);
  f.set(F::kAnglesOutOfRange, (s & state::kAnglesOutOfRange) != 0);
  f.set(F::kCutout, (s & state::kCutout) != 0);
  f.set(F::kUltrasoundDeaf, (s & state::kUltrasoundDeaf) != 0);
  f.set(F::kTooMuchWind, (s & state::kTooMuchWind) != 0);
  f.set(F::kSoftwareFault, (s & state::kSoftwareFault) != 0);
  return f;
}

bool to_navstate(uint32_t ardrone_state, uint32_t sequence, const DemoOption& d,
                 uint32_t drone_time_us, bool time_from_receiver, msg::NavState* out) {
  const float fields[] = {d.theta_mdeg, d.phi_mdeg, d.psi_mdeg, d.vx_mm_s, d.vy_mm_s, d.vz_mm_s};
  for (float f : fields) {
    if (!std::isfinite(f)) return false;
  }
  msg::NavState n;
  n.drone_time_us = Microseconds32::from_raw(drone_time_us);
  n.navdata_seq = static_cast<uint16_t>(sequence & 0xFFFFu);
  n.flags = nav_flags_from_state(ardrone_state);
  n.flags.set(msg::NavFlags::kTimeFromProxy, time_from_receiver);
  const uint32_t major = d.ctrl_state >> 16;
  // An unknown major state (newer firmware) is reported as Default rather than dropped.
  n.ctrl_state = major <= 9 ? static_cast<msg::CtrlState>(major) : msg::CtrlState::Default;
  const uint32_t minor = d.ctrl_state & 0xFFFFu;
  n.ctrl_minor = static_cast<uint8_t>(minor > 255 ? 255 : minor);
  n.battery_pct =
      Percent8::from_raw(static_cast<uint8_t>(d.battery_percent > 100 ? 100 : d.battery_percent));
  n.pitch_mrad = Milliradians16::from_raw(angle_mrad(d.theta_mdeg, false));
  n.roll_mrad = Milliradians16::from_raw(angle_mrad(d.phi_mdeg, false));
  n.yaw_mrad = Milliradians16::from_raw(angle_mrad(d.psi_mdeg, true));
  n.altitude_mm = Millimetres16::from_int(d.altitude_mm);
  n.vx_mm_s = MmPerS16::from_raw(saturate_round(d.vx_mm_s));
  n.vy_mm_s = MmPerS16::from_raw(saturate_round(d.vy_mm_s));
  n.vz_mm_s = MmPerS16::from_raw(saturate_round(d.vz_mm_s));
  *out = n;
  return true;
}

}  // namespace tandem::ardrone
