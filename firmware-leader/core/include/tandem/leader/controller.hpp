// Tracking controller: world-frame position error -> body-frame tilt commands.
//
//   a_w  = a_sp + ff_drag v_sp + Kp (p_sp - p) + Kd (v_sp - v)        (mm/s^2)
//          (feed-forward of the figure's acceleration, and of its velocity against
//          the drone's linear drag; PD on the odometry's position and velocity)
//   a_fwd   =  a_x cos(yaw) + a_y sin(yaw)      (world -> body, yaw clockwise-positive)
//   a_right = -a_x sin(yaw) + a_y cos(yaw)
//   pitch = -a_fwd / (g * euler_angle_max),  roll = a_right / (g * euler_angle_max)
//          (AR.Drone tilt acts as acceleration: pitch nose-down (negative) flies forward)
//   yaw_rate = yaw_rate_sp + Kyaw * shortest_turn(yaw, yaw_sp), / control_yaw
//   gaz      = Kalt * (alt_sp - alt), / control_vz_max
// Every output is clamped to its configured fraction of the drone's maximum. Gains,
// limits and the drone's maxima are parameters (params.hpp).
#pragma once

#include <stdint.h>

#include "tandem/fixmath.hpp"
#include "tandem/leader/params.hpp"
#include "tandem/leader/trajectory.hpp"
#include "tandem/units.hpp"

namespace tandem {
namespace leader {

// The controller's view of the leader (odometry).
struct Estimate {
  MillimetresQ8 x, y;  // world position
  MmPerS16 vx, vy;     // world velocity
  Angle16 yaw;         // world yaw
  Millimetres16 alt;
};

struct ControlOutput {
  CmdFraction roll, pitch, gaz, yaw_rate;
};

// Everything the control law derives from the parameters, recomputed whenever one
// changes so that a control step needs no division: gains per 1000 as Q10 (x 1024 /
// 1000; the defaults are exact), reciprocal full scales, and the limits in Q15.
struct ControlScale {
  enum Gain : uint8_t { kKp, kKd, kFf, kYaw, kAlt, kGains };
  enum Axis : uint8_t { kTilt, kYawRate, kGaz, kAxes };
  int16_t gain_q10[kGains] = {};  // pos_kp, pos_kd, ff_drag, yaw_kp, alt_kp (x 1024/1000)
  // 2^23 / full scale: tilt (g euler_angle_max, mm/s^2), control_yaw (mrad/s),
  // control_vz_max (mm/s) -> a Q15 command after >> 8.
  int32_t per[kAxes] = {};
  int16_t limit_q15[kAxes] = {};  // tilt, yaw and gaz limits
};
ControlScale control_scale(const Params& p);

// Stateless: a pure function of setpoint, estimate and parameters. No integral term:
// with flat trim on the ground and the drone's own attitude loop there is no steady
// bias for one to remove in the model, and it did not fit the 16 KiB flash budget.
ControlOutput control(const Setpoint& sp, const Estimate& est, const ControlScale& k);

}  // namespace leader
}  // namespace tandem
