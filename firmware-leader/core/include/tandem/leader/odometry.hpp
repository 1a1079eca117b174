// Dead reckoning from the AR.Drone's visual odometry: body-frame velocities (NavState
// vx forward, vy right, mm/s) rotated by the yaw into the world frame and integrated
// over the drone's own time stamps (not arrival times, which jitter on the serial link).
//
//   yaw_world = yaw_measured - yaw_at_reset        (clockwise-positive, binary angle)
//   vx_w = vx cos(yaw) - vy sin(yaw)
//   vy_w = vx sin(yaw) + vy cos(yaw)
//   x += (vx_w(k-1) + vx_w(k)) / 2 * dt            (trapezoid, dt from drone_time_us)
//
// With the AR.Drone's clockwise-positive yaw and x forward / y right, this is the
// ordinary rotation (see docs/protocol.md "Conventions"): at yaw +90 deg, flying
// forward moves along world +y. Yaw is unwrapped across +-pi by accumulating the
// shortest turn between samples. No float; exact carries keep sub-step remainders.
#pragma once

#include <stdint.h>

#include "tandem/angle16.hpp"
#include "tandem/messages.hpp"
#include "tandem/units.hpp"

namespace tandem {
namespace leader {

class Odometry {
 public:
  // Longest interval integrated (a longer gap re-bases the clock without moving).
  static constexpr uint32_t kMaxGapUs = 500000;

  // Clears the position and makes the current heading the world x axis (the heading
  // of the next sample if none has arrived yet).
  void reset();
  // Integrates one NavState. Returns the interval it integrated (us), 0 for the first
  // sample, a duplicate, a clock step backwards or a gap over kMaxGapUs.
  uint32_t update(const msg::NavState& n);

  bool valid() const { return have_sample_; }
  MillimetresQ8 x() const { return MillimetresQ8::from_raw(pos_q8_[0]); }
  MillimetresQ8 y() const { return MillimetresQ8::from_raw(pos_q8_[1]); }
  MmPerS16 vx() const { return MmPerS16::from_raw(v_world_[0]); }  // world frame
  MmPerS16 vy() const { return MmPerS16::from_raw(v_world_[1]); }
  Angle16 yaw() const { return last_yaw_ - yaw0_; }  // world yaw
  // Yaw since reset, unwrapped, in binary-angle steps (65536 per turn).
  int32_t yaw_unwrapped() const { return yaw_unwrapped_; }
  Millimetres16 altitude() const { return Millimetres16::from_raw(altitude_mm_); }
  // The interval the last update() integrated, Q16 s (<= 32768); 0 if it integrated none.
  uint16_t dt_q16() const { return dt_q16_; }

 private:
  // Rotates the last body velocity into the world frame.
  void rotate();

  bool have_sample_ = false;
  bool yaw0_set_ = false;  // zero-initialised members only: the AVR's app object is in .bss
  uint32_t last_time_us_ = 0;
  uint16_t last_seq_ = 0;
  Angle16 last_yaw_;  // measured
  Angle16 yaw0_;
  int32_t yaw_unwrapped_ = 0;
  int16_t v_body_[2] = {0, 0};   // last sample, forward / right
  int16_t v_world_[2] = {0, 0};  // last sample, world x / y
  int16_t altitude_mm_ = 0;
  int32_t pos_q8_[2] = {0, 0};
  uint16_t pos_rem_[2] = {0, 0};  // below Q8: 1/512 of a Q8 step
  uint16_t dt_rem_ = 0;           // us -> Q16 s conversion remainder (1/15625 steps)
  uint16_t dt_q16_ = 0;
};

}  // namespace leader
}  // namespace tandem
