// Marker pattern, camera mount and frames: shipped YAML equals the compiled defaults,
// frames are right-handed, bad files are reported with their name.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "tandem/geometry/marker_pattern.hpp"

using namespace tandem::geometry;

namespace {
std::string slurp(const std::string& rel) {
  std::ifstream in(std::string(TANDEM_SOURCE_DIR) + "/" + rel);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
bool fails_with(const std::string& yaml, const std::string& what, bool pattern = true) {
  try {
    if (pattern) {
      parse_pattern_yaml(yaml, "x.yaml");
    } else {
      parse_mount_yaml(yaml, "x.yaml");
    }
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    return msg.rfind("x.yaml: ", 0) == 0 && msg.find(what) != std::string::npos;
  }
  return false;
}
}  // namespace

TEST_CASE("shipped pattern.yaml and mount.yaml equal the defaults", "[geometry]") {
  const MarkerPattern p = parse_pattern_yaml(slurp("follower/config/pattern.yaml"), "pattern.yaml");
  const MarkerPattern d = MarkerPattern::paper();
  CHECK(p.left == d.left);
  CHECK(p.middle == d.middle);
  CHECK(p.right == d.right);
  CHECK(p.ball_radius_m == d.ball_radius_m);
  CHECK(p.leader_from_pattern.isApprox(d.leader_from_pattern));
  const CameraMount m = parse_mount_yaml(slurp("follower/config/mount.yaml"), "mount.yaml");
  CHECK(m.body_from_camera.isApprox(CameraMount::paper_vertical().body_from_camera));
  CHECK((d.right - d.left).norm() == Approx(0.22));
  CHECK(d.middle.x() == Approx(0.10));
}

TEST_CASE("frames are right-handed and the paper's frame is the mirror in z", "[geometry]") {
  CHECK(MarkerPattern::default_leader_from_pattern().linear().determinant() == Approx(1.0));
  CHECK(CameraMount::paper_vertical().body_from_camera.linear().determinant() == Approx(1.0));
  // Pattern x points to the leader's back, z up (body FRD).
  const Eigen::Matrix3d r = MarkerPattern::default_leader_from_pattern().linear();
  CHECK(r.col(0).isApprox(Eigen::Vector3d(-1, 0, 0)));
  CHECK(r.col(2).isApprox(Eigen::Vector3d(0, 0, -1)));
  CHECK(pattern_to_paper({1, 2, 3}) == Eigen::Vector3d(1, 2, -3));
  // Rolled camera: the leader's left/right spread lands on the image y axis.
  const Eigen::Matrix3d c = CameraMount::paper_vertical().body_from_camera.linear();
  CHECK(std::abs(c.transpose().row(1).dot(Eigen::Vector3d(0, 1, 0))) == Approx(1.0));
}

TEST_CASE("bad geometry files are reported with their name", "[geometry]") {
  CHECK(fails_with("left: [0, 1]", "list of 3"));
  CHECK(fails_with("left: [0, a, 1]", "non-number"));
  CHECK(fails_with("left: [0, 0, 0]\nmiddle: [0, 0.1, 0]\nright: [0, 0.2, 0]", "collinear"));
  CHECK(fails_with("ball_radius_m: -1", "out of range"));
  CHECK(fails_with("{", "malformed"));
  CHECK(fails_with("rotation_matrix: [1, 0, 0, 0, 1, 0, 0, 0, -1]", "not a rotation", false));
  CHECK(fails_with("rotation_rpy_deg: [0, 0, 0]\nrotation_matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1]",
                   "not both", false));
}
