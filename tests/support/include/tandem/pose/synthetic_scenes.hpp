// Random follower/leader scenes in the operating range, for the pose tests and the P3P
// benchmark (not linked into the follower): the follower behind the leader, both
// tilted, the pattern fully in the image, ground truth exact. Deterministic per seed.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "tandem/camera/camera_model.hpp"
#include "tandem/geometry/marker_pattern.hpp"

namespace tandem::pose::synthetic {

struct OperatingRange {
  double min_distance_m = 0.3;  // camera to pattern origin
  double max_distance_m = 5.0;
  double max_leader_tilt_rad = 20.0 * M_PI / 180;    // roll and pitch, each uniform
  double max_follower_tilt_rad = 20.0 * M_PI / 180;  // roll and pitch, each uniform
  double max_relative_yaw_rad = 30.0 * M_PI / 180;   // follower heading vs leader
  double image_margin_px = 2.0;                      // beyond the ball's image radius
  // Two balls whose images touch are one blob to a detector: no such scenes.
  bool reject_overlapping_balls = true;
};

struct Scene {
  Eigen::Isometry3d camera_from_pattern = Eigen::Isometry3d::Identity();  // the truth
  Eigen::Matrix3d world_from_follower = Eigen::Matrix3d::Identity();      // world z down
  Eigen::Matrix3d world_from_leader = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gravity_cam = Eigen::Vector3d::UnitZ();  // unit, down, camera frame
  std::array<Eigen::Vector3d, 3> centres_cam;              // ball centres: left, middle, right
  std::array<Eigen::Vector3d, 3> bearings;                 // unit, same order
  std::array<Eigen::Vector2d, 3> pixels;                   // projected centres (distorted)
  std::array<double, 3> radius_px{};                       // f * r / d
};

inline Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The centre of the bounding box of a ball's image, by sampling the silhouette (the
// tangent cone's rays through the lens): what a bounding-box detector measures without
// noise, independent of the closed-form model in sphere_projection.hpp.
inline Eigen::Vector2d blob_centre_px(const camera::CameraModel& cam,
                                      const Eigen::Vector3d& centre_cam, double radius_m,
                                      int samples = 1440) {
  const double d = centre_cam.norm();
  const Eigen::Vector3d a = centre_cam / d;
  const double rho = std::asin(std::min(1.0, radius_m / d));
  const Eigen::Vector3d e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (int k = 0; k < samples; ++k) {
    const double phi = 2 * M_PI * k / samples;
    const Eigen::Vector3d ray =
        std::cos(rho) * a + std::sin(rho) * (std::cos(phi) * e1 + std::sin(phi) * e2);
    Eigen::Vector2d px;
    if (!cam.project(ray, &px)) continue;
    lo = lo.cwiseMin(px), hi = hi.cwiseMax(px);
  }
  return 0.5 * (lo + hi);
}

// The area centroid of a ball's image, from the sampled silhouette polygon.
inline Eigen::Vector2d blob_centroid_px(const camera::CameraModel& cam,
                                        const Eigen::Vector3d& centre_cam, double radius_m,
                                        int samples = 1440) {
  const double d = centre_cam.norm();
  const Eigen::Vector3d a = centre_cam / d;
  const double rho = std::asin(std::min(1.0, radius_m / d));
  const Eigen::Vector3d e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  double area = 0, cx = 0, cy = 0;
  Eigen::Vector2d prev, first;
  for (int k = 0; k <= samples; ++k) {
    const double phi = 2 * M_PI * k / samples;
    const Eigen::Vector3d ray =
        std::cos(rho) * a + std::sin(rho) * (std::cos(phi) * e1 + std::sin(phi) * e2);
    Eigen::Vector2d px;
    cam.project(ray, &px);
    if (k > 0) {
      const double w = prev.x() * px.y() - px.x() * prev.y();
      area += w, cx += (prev.x() + px.x()) * w, cy += (prev.y() + px.y()) * w;
    }
    prev = px;
  }
  return {cx / (3 * area), cy / (3 * area)};
}

class SceneGenerator {
 public:
  SceneGenerator(const camera::CameraModel& cam, const geometry::MarkerPattern& pattern,
                 const geometry::CameraMount& mount, const OperatingRange& range,
                 std::uint64_t seed)
      : cam_(cam), pattern_(pattern), mount_(mount), range_(range), rng_(seed) {}

  // Rejection-samples until the pattern is fully visible from behind the leader.
  Scene next() {
    for (;;) {
      Scene s;
      if (draw(s)) return s;
    }
  }

  std::mt19937_64& rng() { return rng_; }

 private:
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }

  bool draw(Scene& s) {
    const double ft = range_.max_follower_tilt_rad, lt = range_.max_leader_tilt_rad;
    const double yaw_f = uniform(-M_PI, M_PI);
    s.world_from_follower = rpy(uniform(-ft, ft), uniform(-ft, ft), yaw_f);
    const double dyaw = range_.max_relative_yaw_rad;
    s.world_from_leader = rpy(uniform(-lt, lt), uniform(-lt, lt), yaw_f + uniform(-dyaw, dyaw));
    const Eigen::Matrix3d world_from_camera =
        s.world_from_follower * mount_.body_from_camera.linear();
    const Eigen::Matrix3d world_from_pattern =
        s.world_from_leader * pattern_.leader_from_pattern.linear();
    const auto& k = cam_.intrinsics();
    const Eigen::Vector2d px(uniform(0, k.width - 1), uniform(0, k.height - 1));
    const double d = uniform(range_.min_distance_m, range_.max_distance_m);
    s.camera_from_pattern.linear() = world_from_camera.transpose() * world_from_pattern;
    s.camera_from_pattern.translation() = d * cam_.pixel_to_bearing(px);
    s.gravity_cam = world_from_camera.transpose() * Eigen::Vector3d::UnitZ();
    // From behind: the camera on the pattern's +x side.
    if (!((s.camera_from_pattern.inverse().translation()).x() > 0)) return false;
    const std::array<Eigen::Vector3d, 3> pts{pattern_.left, pattern_.middle, pattern_.right};
    for (int i = 0; i < 3; ++i) {
      s.centres_cam[i] = s.camera_from_pattern * pts[i];
      s.bearings[i] = s.centres_cam[i].normalized();
      const double dist = s.centres_cam[i].norm();
      s.radius_px[i] = k.fx * std::tan(std::asin(std::min(1.0, pattern_.ball_radius_m / dist)));
      if (!cam_.project(s.centres_cam[i], &s.pixels[i])) return false;
      const double m = s.radius_px[i] + range_.image_margin_px;
      if (s.pixels[i].x() < m || s.pixels[i].y() < m || s.pixels[i].x() > k.width - 1 - m ||
          s.pixels[i].y() > k.height - 1 - m) {
        return false;
      }
      // Behind the lens edge the distortion polynomial folds back: stay where it is
      // monotonic (the reference lens is fine inside its 640x480 image).
      Eigen::Vector3d back = cam_.pixel_to_bearing(s.pixels[i]);
      if ((back - s.bearings[i]).norm() > 1e-9) return false;
    }
    for (int a = 0; a < 3 && range_.reject_overlapping_balls; ++a) {
      for (int b = a + 1; b < 3; ++b) {
        if ((s.pixels[a] - s.pixels[b]).norm() < s.radius_px[a] + s.radius_px[b] + 1) return false;
      }
    }
    return true;
  }

  camera::CameraModel cam_;
  geometry::MarkerPattern pattern_;
  geometry::CameraMount mount_;
  OperatingRange range_;
  std::mt19937_64 rng_;
};

}  // namespace tandem::pose::synthetic
