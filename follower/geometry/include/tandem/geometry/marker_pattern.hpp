// The leader's marker: three 40 mm orange balls in a horizontal 22 cm x 10 cm triangle,
// and the frames it defines. Shared by the renderer, the pose solver and the control.
//
// Pattern frame (right-handed): origin midway between the left and right balls,
//   x  towards the leader's back (where the follower flies),
//   y  towards the leader's right,
//   z  up.
// The paper's frame is x back, y right, z down, which is left-handed; it is the pattern
// frame with z negated (pattern_to_paper). Results are reported in both.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace tandem::geometry {

struct MarkerPattern {
  // Ball centres in the pattern frame, metres. Left/right as seen by the leader.
  Eigen::Vector3d left{0.0, -0.11, 0.0};
  Eigen::Vector3d middle{0.10, 0.0, 0.0};
  Eigen::Vector3d right{0.0, 0.11, 0.0};
  double ball_radius_m = 0.020;
  // Pose of the pattern frame in the leader's body frame (FRD: x forward, y right,
  // z down): p_body = leader_from_pattern * p_pattern. Default: pattern 12 cm above
  // the hull centre, x back, y right, z up.
  Eigen::Isometry3d leader_from_pattern = default_leader_from_pattern();

  // The paper's triangle: 22 cm between the outer balls, the middle ball 10 cm towards
  // the follower. Which way the 10 cm points on the real leader is unverified; the
  // YAML file can flip it (middle: [-0.10, 0, 0]).
  static MarkerPattern paper() { return MarkerPattern(); }
  static Eigen::Isometry3d default_leader_from_pattern();
};

// Paper frame (x back, y right, z down) from pattern frame coordinates.
inline Eigen::Vector3d pattern_to_paper(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), -p.z()};
}

// Camera mounting on a body (FRD): p_body = body_from_camera * p_camera, camera frame
// as in CameraModel (x right, y down, z optical axis).
struct CameraMount {
  Eigen::Isometry3d body_from_camera = Eigen::Isometry3d::Identity();
  // The paper's follower camera: looking forward, rolled 90 degrees so that the
  // horizontal marker spreads along the image y axis: image x = body down,
  // image y = body left, optical axis = body forward; 10 cm ahead of the centre.
  static CameraMount paper_vertical();
};

// YAML loaders. Pattern: {left: [x,y,z], middle: [...], right: [...], ball_radius_m,
// leader_from_pattern: {rotation_rpy_deg: [r,p,y], translation_m: [x,y,z]}} (all optional,
// defaults above). Mount: {rotation_rpy_deg: [...], translation_m: [...]} or
// {rotation_matrix: [9 values, row-major], translation_m: [...]}. Throw
// std::runtime_error starting with `source` on malformed input.
MarkerPattern parse_pattern_yaml(const std::string& yaml_text, const std::string& source);
CameraMount parse_mount_yaml(const std::string& yaml_text, const std::string& source);

}  // namespace tandem::geometry
