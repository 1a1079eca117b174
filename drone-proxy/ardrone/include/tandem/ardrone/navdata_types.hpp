// AR.Drone navdata as the drone reports it (SDK navdata_common.h semantics, units as
// on the wire): the state word's bits, control states, the demo and time options.
// Shared by the navdata codec, the drone model/emulator and the NavState conversion.
#pragma once

#include <cstdint>

namespace tandem::ardrone {

constexpr uint32_t kNavdataHeader = 0x55667788u;

// ardrone_state bits (SDK config.h).
namespace state {
constexpr uint32_t kFlying = 1u << 0;
constexpr uint32_t kVideoEnabled = 1u << 1;
constexpr uint32_t kVisionEnabled = 1u << 2;
constexpr uint32_t kControlAlgo = 1u << 3;  // 0 euler, 1 angular rate
constexpr uint32_t kAltitudeControl = 1u << 4;
constexpr uint32_t kUserFeedbackStart = 1u << 5;
constexpr uint32_t kCommandAck = 1u << 6;
constexpr uint32_t kCameraReady = 1u << 7;
constexpr uint32_t kTravelling = 1u << 8;
constexpr uint32_t kUsbReady = 1u << 9;
constexpr uint32_t kNavdataDemo = 1u << 10;       // 1: demo options only
constexpr uint32_t kNavdataBootstrap = 1u << 11;  // 1: no options at all
constexpr uint32_t kMotorsProblem = 1u << 12;
constexpr uint32_t kComLost = 1u << 13;
constexpr uint32_t kSoftwareFault = 1u << 14;
constexpr uint32_t kLowBattery = 1u << 15;
constexpr uint32_t kUserEmergencyLanding = 1u << 16;
constexpr uint32_t kTimerElapsed = 1u << 17;
constexpr uint32_t kMagnetoNeedsCalib = 1u << 18;
constexpr uint32_t kAnglesOutOfRange = 1u << 19;
constexpr uint32_t kTooMuchWind = 1u << 20;
constexpr uint32_t kUltrasoundDeaf = 1u << 21;
constexpr uint32_t kCutout = 1u << 22;
constexpr uint32_t kPicVersionOk = 1u << 23;
constexpr uint32_t kAtCodecThreadOn = 1u << 24;
constexpr uint32_t kNavdataThreadOn = 1u << 25;
constexpr uint32_t kVideoThreadOn = 1u << 26;
constexpr uint32_t kAcquisitionThreadOn = 1u << 27;
constexpr uint32_t kCtrlWatchdog = 1u << 28;
constexpr uint32_t kAdcWatchdog = 1u << 29;
constexpr uint32_t kComWatchdog = 1u << 30;
constexpr uint32_t kEmergency = 1u << 31;
}  // namespace state

// Major control states (ctrl_state >> 16), SDK control_states.h.
enum class CtrlMajor : uint16_t {
  Default = 0,
  Init = 1,
  Landed = 2,
  Flying = 3,
  Hovering = 4,
  Test = 5,
  TakingOff = 6,
  GotoFix = 7,
  Landing = 8,
  Looping = 9,
};

constexpr uint32_t make_ctrl_state(CtrlMajor major, uint16_t minor) {
  return (static_cast<uint32_t>(major) << 16) | minor;
}

// Option 0, "demo" (148 bytes on the wire; the deprecated detection/camera fields are
// not modelled). Units exactly as the drone sends them.
struct DemoOption {
  uint32_t ctrl_state = 0;       // major << 16 | minor
  uint32_t battery_percent = 0;  // 0..100 (the SDK comment says mV; it is a percentage)
  float theta_mdeg = 0;          // pitch, millidegrees, positive nose up
  float phi_mdeg = 0;            // roll, millidegrees, positive right side down
  float psi_mdeg = 0;            // yaw, millidegrees, clockwise-positive from above
  int32_t altitude_mm = 0;       // height above ground
  float vx_mm_s = 0;             // body forward velocity estimate
  float vy_mm_s = 0;             // body right velocity estimate
  float vz_mm_s = 0;             // body down velocity estimate (often 0 on real drones)
  uint32_t num_frames = 0;       // video frame counter (unused)
};

// Option 1, "time": top 11 bits seconds, low 21 bits microseconds (wraps every 2048 s).
struct TimeOption {
  uint32_t raw = 0;
  static constexpr TimeOption from_us(uint64_t us) {
    const uint64_t s = (us / 1000000u) % 2048u;
    return TimeOption{static_cast<uint32_t>((s << 21) | (us % 1000000u))};
  }
  constexpr uint64_t to_us() const {
    return static_cast<uint64_t>(raw >> 21) * 1000000u + (raw & 0x1FFFFFu);
  }
};

}  // namespace tandem::ardrone
