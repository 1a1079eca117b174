// Frames: the P3P result in the pattern, paper, follower and leader frames, the relative
// yaw's sign, gravity in the rolled camera.
#include <catch2/catch.hpp>

#include "tandem/pose/relative_pose.hpp"
#include "tandem/pose/synthetic_scenes.hpp"

using namespace tandem;
using namespace tandem::pose;

TEST_CASE("follower 1.6 m behind and 0.3 m above, turned 10 degrees right", "[pose][frames]") {
  const geometry::MarkerPattern pattern = geometry::MarkerPattern::paper();
  const geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
  Eigen::Isometry3d leader_from_follower = Eigen::Isometry3d::Identity();
  leader_from_follower.linear() = synthetic::rpy(0, 0, 10.0 * M_PI / 180);
  leader_from_follower.translation() = Eigen::Vector3d(-1.6, 0, -0.3);  // FRD: behind, above
  const Eigen::Isometry3d camera_from_pattern = mount.body_from_camera.inverse() *
                                                leader_from_follower.inverse() *
                                                pattern.leader_from_pattern;
  const RelativePose r = relative_pose(camera_from_pattern, pattern, mount);
  // The pattern sits 12 cm above the leader's centre: the follower is 18 cm above it.
  CHECK(r.follower_in_pattern_m.isApprox(Eigen::Vector3d(1.6, 0, 0.18), 1e-12));
  CHECK(r.follower_in_paper_m.isApprox(Eigen::Vector3d(1.6, 0, -0.18), 1e-12));  // z down
  CHECK(r.relative_yaw_rad == Approx(10.0 * M_PI / 180));
  CHECK(r.relative_pitch_rad == Approx(0).margin(1e-12));
  CHECK(r.relative_roll_rad == Approx(0).margin(1e-12));
  CHECK(r.leader_from_follower.isApprox(leader_from_follower, 1e-12));
  // The camera is 10 cm ahead of the follower's centre, along its (turned) heading.
  const Eigen::Vector3d ahead = r.pattern_from_follower.linear() * Eigen::Vector3d(0.10, 0, 0);
  CHECK((r.camera_in_pattern_m - r.follower_in_pattern_m).isApprox(ahead, 1e-12));
  CHECK(ahead.x() < 0);  // the follower looks forward, towards -x of the pattern
}

TEST_CASE("gravity in the rolled camera", "[pose][frames]") {
  const geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
  // Level: image x is body down, so gravity points to the image's right.
  CHECK(gravity_in_camera(0, 0, mount).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  // Nose up 20 degrees: gravity turns towards the optical axis's back (-z of the camera).
  const Eigen::Vector3d g = gravity_in_camera(0, 20.0 * M_PI / 180, mount);
  CHECK(g.norm() == Approx(1.0));
  CHECK(g.z() == Approx(-std::sin(20.0 * M_PI / 180)));
}
