#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

#include "tandem/geometry/marker_pattern.hpp"

namespace tandem::geometry {

namespace {
[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

YAML::Node load(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(source, "malformed YAML: " + std::string(e.what()));
  }
  if (!root.IsMap()) fail(source, "expected a mapping");
  return root;
}

std::vector<double> numbers(const YAML::Node& n, const std::string& key, size_t count,
                            const std::string& source) {
  if (!n.IsSequence() || n.size() != count) {
    fail(source, "'" + key + "' must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> v;
  for (const auto& x : n) {
    try {
      v.push_back(x.as<double>());
    } catch (const YAML::Exception&) {
      fail(source, "'" + key + "' holds a non-number");
    }
    if (!std::isfinite(v.back())) fail(source, "'" + key + "' holds a non-finite number");
  }
  return v;
}

Eigen::Vector3d vec3(const YAML::Node& n, const std::string& key, const std::string& source) {
  const auto v = numbers(n, key, 3, source);
  return {v[0], v[1], v[2]};
}

// Roll-pitch-yaw in degrees, applied as R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy_deg(const Eigen::Vector3d& rpy) {
  const double k = M_PI / 180.0;
  return (Eigen::AngleAxisd(rpy.z() * k, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y() * k, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x() * k, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d transform(const YAML::Node& n, const std::string& key,
                            const Eigen::Isometry3d& fallback, const std::string& source) {
  if (!n.IsMap()) fail(source, "'" + key + "' must be a mapping");
  Eigen::Isometry3d t = fallback;
  if (n["rotation_rpy_deg"] && n["rotation_matrix"]) {
    fail(source, "'" + key + "': give rotation_rpy_deg or rotation_matrix, not both");
  }
  if (n["rotation_rpy_deg"])
    t.linear() = rpy_deg(vec3(n["rotation_rpy_deg"], "rotation_rpy_deg", source));
  if (n["rotation_matrix"]) {
    const auto m = numbers(n["rotation_matrix"], "rotation_matrix", 9, source);
    Eigen::Matrix3d r;
    r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
    if ((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
        std::fabs(r.determinant() - 1) > 1e-6) {
      fail(source, "'" + key + "': rotation_matrix is not a rotation (orthonormal, det +1)");
    }
    t.linear() = r;
  }
  if (n["translation_m"]) t.translation() = vec3(n["translation_m"], "translation_m", source);
  return t;
}
}  // namespace

MarkerPattern parse_pattern_yaml(const std::string& text, const std::string& source) {
  const YAML::Node root = load(text, source);
  MarkerPattern p;
  if (root["left"]) p.left = vec3(root["left"], "left", source);
  if (root["middle"]) p.middle = vec3(root["middle"], "middle", source);
  if (root["right"]) p.right = vec3(root["right"], "right", source);
  if (root["ball_radius_m"]) {
    try {
      p.ball_radius_m = root["ball_radius_m"].as<double>();
    } catch (const YAML::Exception&) {
      fail(source, "'ball_radius_m' must be a number");
    }
    if (!(p.ball_radius_m > 0 && p.ball_radius_m < 0.5))
      fail(source, "'ball_radius_m' out of range (0, 0.5) m");
  }
  if (root["leader_from_pattern"]) {
    p.leader_from_pattern = transform(root["leader_from_pattern"], "leader_from_pattern",
                                      p.leader_from_pattern, source);
  }
  const double area = (p.middle - p.left).cross(p.right - p.left).norm();
  if (area < 1e-4) fail(source, "the three balls are (nearly) collinear");
  return p;
}

CameraMount parse_mount_yaml(const std::string& text, const std::string& source) {
  const YAML::Node root = load(text, source);
  CameraMount m = CameraMount::paper_vertical();
  m.body_from_camera = transform(root, "mount", m.body_from_camera, source);
  return m;
}

}  // namespace tandem::geometry
