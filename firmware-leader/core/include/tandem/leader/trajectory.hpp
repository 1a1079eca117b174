// The leader's figures as pure functions of time: position, velocity and acceleration
// (the controller's feed-forward), yaw and yaw rate, computed from the formulas at
// every control step (no tables). World frame: x and y are the leader's forward and
// right at mission start, origin at the start point; yaw clockwise-positive from above.
//
//   hover        hold the origin for hover_time
//   line         along world y (the leader's sideways axis) from 0 to L and back,
//                N times: 2N rest-to-rest passes with MotionProfile ramps
//   circle       diameter D, N rounds, centre at (-D/2, 0): the leader starts on the
//                circle facing away from the centre, and its yaw follows the radius,
//                so its x axis stays perpendicular to the circumference and the marker
//                pattern on its back faces the centre:
//                  theta = s/R,  p = (R (cos theta - 1), R sin theta),  yaw = theta
//   figure-eight lemniscate of Gerono through the origin, length W along y and width H
//                along x, N rounds, constant yaw:
//                  p = (H/2 sin 2phi, W/2 sin phi),  phi = u / r,  2r = floor(sqrt(W^2 + 4 H^2))
//                (r ~ sqrt((W/2)^2 + H^2) is the largest |dp/dphi|: the speed stays within
//                the profile's, to the 2e-4 of rounding 2r down to whole mm)
//   waypoints    straight rest-to-rest segments through the uploaded list, each with
//                its own speed and hold time; each waypoint's yaw is the yaw setpoint
//                from the start of its segment (the yaw loop turns at its rate limit)
// Path coordinates (s, u) follow one MotionProfile over the whole figure (line: per
// pass; waypoints: per segment), so position and velocity are continuous everywhere,
// including lap boundaries, and both ends are at rest.
//
// Velocity, acceleration and yaw-rate feed-forward are central differences of the
// position formula over h = 1/8 s (exact arithmetic: /2h and /h^2 are shifts):
//   v = (p(t+h) - p(t-h)) / 2h,   a = (p(t+h) - 2 p(t) + p(t-h)) / h^2
// Their truncation errors are p''' h^2/6 and p'''' h^2/12, and the ~0.1 mm rounding of
// the positions adds 0.1 mm/(2h) and 0.4 mm/h^2: h = 1/8 s balances the two (bounds
// asserted against the analytic derivatives by tests/leader). Before the start and after
// the end the figure is at rest, so the differences are continuous there too.
#pragma once

#include <stdint.h>

#include "tandem/angle16.hpp"
#include "tandem/leader/motion_profile.hpp"
#include "tandem/leader/params.hpp"
#include "tandem/leader/waypoint_list.hpp"
#include "tandem/messages.hpp"
#include "tandem/units.hpp"

namespace tandem {
namespace leader {

struct Setpoint {
  MillimetresQ8 x, y;  // world position
  MmPerS16 vx, vy;     // world velocity
  MmPerS2_16 ax, ay;   // world acceleration
  Millimetres16 alt;   // height above ground
  Angle16 yaw;         // world yaw
  MradPerS16 yaw_rate;
  uint8_t repetition = 0;  // lap (circle, eight), pass (line) or segment (waypoints), from 0
  bool done = false;       // past the end of the figure
};

// BadParams: a size or count of zero; NoWaypoints: no complete list; TooLong: the figure
// (or a waypoint segment) would last more than 2^31 us.
enum class PlanResult : uint8_t { Ok, BadParams, NoWaypoints, TooLong };

class Trajectory {
 public:
  // Half-width of the central differences, us (1/8 s).
  static constexpr uint32_t kDiffUs = 125000;

  // Prepares the figure from the parameters (shape, speed_mm_s, accel_mm_s2, the
  // shape's size and repetitions, altitude_mm); `waypoints` must stay unchanged while it
  // is flown.
  PlanResult plan(const Params& p, const WaypointList* waypoints);
  // The setpoint `t_us` after the figure started (t_us <= 2^31; after the end, the end
  // point at rest).
  Setpoint at(uint32_t t_us) const;
  uint32_t duration_us() const { return duration_us_; }
  msg::TrajectoryShape shape() const { return shape_; }

 private:
  struct Pose {
    int32_t xy_q8[2];  // world x, y
    int16_t alt_mm;
    Angle16 yaw;
    uint8_t repetition;
  };
  Pose rest_pose(uint8_t repetition) const;  // the origin at the figure's height
  Pose pose(uint32_t t_us) const;
  Pose line(uint32_t t_us) const;
  Pose round_figure(uint32_t t_us) const;  // circle and figure-eight
  Pose waypoint(uint32_t t_us) const;
  // Waypoint segment i's deltas (x, y, alt; mm) into d.
  void segment(uint8_t i, int16_t* d) const;
  void load_segment(uint8_t i) const;
  // Where segment i starts: the previous waypoint, or the start point.
  const WaypointEntry& segment_start(uint8_t i) const;

  // Scalars first: members within 63 bytes of `this` are cheapest to reach on the AVR.
  msg::TrajectoryShape shape_ = msg::TrajectoryShape::Hover;
  uint8_t reps_ = 0;
  mutable uint8_t pass_hint_ = 0;  // line: the pass of the last evaluation (a search hint)
  mutable bool segment_valid_ = false;
  mutable uint8_t segment_index_ = 0;
  uint16_t size_a_mm_ = 0;  // line L, circle D, eight W
  uint16_t size_b_mm_ = 0;  // eight H
  int16_t altitude_mm_ = 0;
  uint16_t accel_mm_s2_ = 0;
  uint16_t speed_mm_s_ = 0;
  uint32_t duration_us_ = 0;
  uint32_t pass_us_ = 0;    // line: one pass
  uint32_t lap_q8_ = 0;     // circle/eight: path length of one lap (Q8 mm)
  uint32_t turn_gain_ = 0;  // circle/eight: 2^48 / lap_q8 (binary angle of s, Q32)
  const WaypointList* waypoints_ = nullptr;
  mutable int16_t seg_d_mm_[3] = {};  // waypoint segment: dx, dy, dalt
  MotionProfile profile_;             // the whole figure, or one line pass
  mutable MotionProfile segment_;     // the current waypoint segment
  WaypointEntry start_;               // the origin at the figure's height
  // Waypoint segments as planned: end time (move + hold) and what restore() needs.
  struct SegmentPlan {
    uint32_t end_us = 0;
    uint32_t ramp_us = 0;
    uint32_t cruise_us = 0;
    uint16_t speed_mm_s = 0;
    uint32_t gain = 0;  // 2^40 / length_q8, saturated
  };
  SegmentPlan segments_[WaypointList::kCapacity];
};

}  // namespace leader
}  // namespace tandem
