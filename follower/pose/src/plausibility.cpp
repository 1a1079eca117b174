#include "tandem/pose/plausibility.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::pose {

Plausibility assess_plausibility(const P3PSolution& s, const Eigen::Vector3d& up_cam,
                                 bool up_is_gravity, const PlausibilityConfig& config) {
  Plausibility p;
  p.distance_m = s.t.norm();
  p.in_range =
      p.distance_m >= config.min_distance_m && p.distance_m <= config.max_distance_m && s.t.z() > 0;
  p.tilt_rad = std::acos(std::clamp(s.R.col(2).dot(up_cam), -1.0, 1.0));
  p.upright =
      p.tilt_rad <= (up_is_gravity ? config.max_leader_tilt_rad : config.max_relative_tilt_rad);
  const Eigen::Vector3d c = -(s.R.transpose() * s.t);  // camera centre, pattern frame
  p.view_angle_rad = std::atan2(std::hypot(c.y(), c.z()), c.x());
  p.from_behind = p.view_angle_rad <= config.max_view_angle_rad;
  return p;
}

}  // namespace tandem::pose
