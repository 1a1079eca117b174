// Operating-range constraints that pick the physical P3P solution (docs/pose.md §6).
// In the follower's range the other solutions are the pattern flipped towards the
// camera: steeply tilted and seen from the front, so upright + seen-from-behind
// separate them with a wide margin (measured: wrong solutions >= 56 degrees from
// gravity, true ones <= 28 degrees with both drones tilted up to 20 degrees).
#pragma once

#include <Eigen/Core>

#include "tandem/pose/p3p.hpp"

namespace tandem::pose {

struct PlausibilityConfig {
  double min_distance_m = 0.3;  // camera centre to pattern origin
  double max_distance_m = 5.0;
  // Pattern up (its z axis) against gravity up, when the follower IMU gives gravity:
  // the leader's own tilt (<= 28 degrees in the test range) plus the estimate's error
  // (p99.9 13 degrees at 5 m with 0.5 px noise).
  double max_leader_tilt_rad = 45.0 * M_PI / 180;
  // Pattern up against the follower body's up when gravity is unknown: both drones'
  // tilts add up.
  double max_relative_tilt_rad = 65.0 * M_PI / 180;
  // Angle between the pattern's +x axis (the leader's back) and the direction from the
  // pattern origin to the camera: the follower flies behind the leader.
  double max_view_angle_rad = 90.0 * M_PI / 180;
};

struct Plausibility {
  double distance_m = 0;
  double tilt_rad = 0;
  double view_angle_rad = 0;
  bool in_range = false, upright = false, from_behind = false;
  bool ok() const { return in_range && upright && from_behind; }
};

// `up_cam`: the reference up direction in the camera frame (unit): minus gravity if
// `up_is_gravity`, else the follower body's up axis.
Plausibility assess_plausibility(const P3PSolution& camera_from_pattern,
                                 const Eigen::Vector3d& up_cam, bool up_is_gravity,
                                 const PlausibilityConfig& config);

}  // namespace tandem::pose
