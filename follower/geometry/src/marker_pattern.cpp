#include "tandem/geometry/marker_pattern.hpp"

namespace tandem::geometry {

Eigen::Isometry3d MarkerPattern::default_leader_from_pattern() {
  Eigen::Matrix3d r;
  // Columns: pattern x, y, z expressed in the leader body (FRD).
  r << -1, 0, 0,  //
      0, 1, 0,    //
      0, 0, -1;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = Eigen::Vector3d(0.0, 0.0, -0.12);  // 12 cm above the centre (z down)
  return t;
}

CameraMount CameraMount::paper_vertical() {
  Eigen::Matrix3d r;
  // Columns: camera x (image right), y (image down), z (optical axis) in the body (FRD).
  r << 0, 0, 1,  //
      0, -1, 0,  //
      1, 0, 0;
  CameraMount m;
  m.body_from_camera.linear() = r;
  m.body_from_camera.translation() = Eigen::Vector3d(0.10, 0.0, 0.0);
  return m;
}

}  // namespace tandem::geometry
