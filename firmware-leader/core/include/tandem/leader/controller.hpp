// Tracking controller: world-frame position error -> body-frame tilt commands.
//
//   a_w  = a_sp + ff_drag v_sp + Kp (p_sp - p) + Kd (v_sp - v) + I     (mm/s^2)
//   I   += Ki (p_sp - p) dt, |I| <= pos_i_limit, frozen while the tilt saturates
//          (feed-forward of the figure's acceleration, and of its velocity against
//          the drone's linear drag; PID on the odometry's position and velocity)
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

#include "tandem/angle16.hpp"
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
  enum Gain : uint8_t { kKp, kKd, kFf, kYaw, kAlt, kKi, kGains };
  enum Axis : uint8_t { kTilt, kYawRate, kGaz, kAxes };
  int16_t gain_q10[kGains] = {};  // pos_kp, pos_kd, ff_drag, yaw_kp, alt_kp, pos_ki (x 1024/1000)
  int32_t i_limit_mm_s2_q16 = 0;  // pos_i_limit_mm_s2 << 16
  // 2^23 / full scale: tilt (g euler_angle_max, mm/s^2), control_yaw (mrad/s),
  // control_vz_max (mm/s) -> a Q15 command after >> 8.
  int32_t per[kAxes] = {};
  int16_t limit_q15[kAxes] = {};  // tilt, yaw and gaz limits
};
ControlScale control_scale(const Params& p);

// The position integral, world x and y, as the acceleration it commands (Q16 mm/s^2).
// The caller zeroes it whenever the position loop is not in charge (a new mission,
// take-off, hover, landing).
struct ControlIntegral {
  int32_t accel_mm_s2_q16[2] = {0, 0};
};

// A pure function of setpoint, estimate, parameters and the integral so far; with
// `integral` it also integrates the position error over dt_q16 (Q16 s, the odometry's
// interval). Without one (nullptr) it is the PD + feed-forward law alone.
ControlOutput control(const Setpoint& sp, const Estimate& est, const ControlScale& k,
                      ControlIntegral* integral = nullptr, uint16_t dt_q16 = 0);

}  // namespace leader
}  // namespace tandem
