// The P3P result expressed in the frames the follower uses (docs/pose.md §1):
//   pattern  right-handed: x to the leader's back, y to its right, z up (origin midway
//            between the outer balls);
//   paper    the paper's left-handed frame x back, y right, z down = pattern, z negated
//            (positions as in its Table I);
//   camera   OpenCV: x image right, y image down, z optical axis;
//   follower body / leader body  FRD: x forward, y right, z down.
#pragma once

#include <Eigen/Geometry>

#include "tandem/geometry/marker_pattern.hpp"

namespace tandem::pose {

struct RelativePose {
  Eigen::Isometry3d camera_from_pattern = Eigen::Isometry3d::Identity();    // the P3P solution
  Eigen::Isometry3d pattern_from_follower = Eigen::Isometry3d::Identity();  // follower body
  Eigen::Isometry3d leader_from_follower = Eigen::Isometry3d::Identity();   // in leader FRD
  Eigen::Vector3d follower_in_pattern_m = Eigen::Vector3d::Zero();          // follower body origin
  Eigen::Vector3d follower_in_paper_m = Eigen::Vector3d::Zero();  // same point, paper frame
  Eigen::Vector3d camera_in_pattern_m = Eigen::Vector3d::Zero();  // camera centre
  // ZYX Euler angles of leader_from_follower (FRD conventions: yaw positive when the
  // follower is turned to the right, clockwise seen from above, relative to the leader).
  double relative_yaw_rad = 0, relative_pitch_rad = 0, relative_roll_rad = 0;
};

RelativePose relative_pose(const Eigen::Isometry3d& camera_from_pattern,
                           const geometry::MarkerPattern& pattern,
                           const geometry::CameraMount& mount);

// Gravity (unit, pointing down) in the camera frame from the follower's roll and pitch
// (FRD, ZYX Euler; yaw does not matter), e.g. from its IMU.
Eigen::Vector3d gravity_in_camera(double roll_rad, double pitch_rad,
                                  const geometry::CameraMount& mount);

}  // namespace tandem::pose
