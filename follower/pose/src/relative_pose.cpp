#include "tandem/pose/relative_pose.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::pose {

RelativePose relative_pose(const Eigen::Isometry3d& camera_from_pattern,
                           const geometry::MarkerPattern& pattern,
                           const geometry::CameraMount& mount) {
  RelativePose r;
  r.camera_from_pattern = camera_from_pattern;
  r.pattern_from_follower = camera_from_pattern.inverse() * mount.body_from_camera.inverse();
  r.leader_from_follower = pattern.leader_from_pattern * r.pattern_from_follower;
  r.follower_in_pattern_m = r.pattern_from_follower.translation();
  r.follower_in_paper_m = geometry::pattern_to_paper(r.follower_in_pattern_m);
  r.camera_in_pattern_m = camera_from_pattern.inverse().translation();
  const Eigen::Matrix3d& m = r.leader_from_follower.linear();
  r.relative_yaw_rad = std::atan2(m(1, 0), m(0, 0));
  r.relative_pitch_rad = std::asin(std::clamp(-m(2, 0), -1.0, 1.0));
  r.relative_roll_rad = std::atan2(m(2, 1), m(2, 2));
  return r;
}

Eigen::Vector3d gravity_in_camera(double roll_rad, double pitch_rad,
                                  const geometry::CameraMount& mount) {
  const Eigen::Matrix3d world_from_body = (Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                                           Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                                              .toRotationMatrix();
  return mount.body_from_camera.linear().transpose() *
         (world_from_body.transpose() * Eigen::Vector3d::UnitZ());
}

}  // namespace tandem::pose
