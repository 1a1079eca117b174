// What the camera renderer draws (docs/vision.md, "Renderer"): a follower camera, the
// leader (AR.Drone hull + the three-ball marker), a room with clutter, lighting and the
// sensor. Frames: world NED (x north, y east, z down, floor at z = 0); leader body FRD;
// camera as in tandem::camera (x right, y down, z optical axis). Poses are at
// mid-exposure; twists give the motion over the exposure (motion blur).
#pragma once

#include <stdint.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "tandem/camera/camera_model.hpp"
#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/vision/pixel_format.hpp"

namespace tandem::render {

// Rigid-body velocity: of the body origin, and angular, both in world axes.
struct Twist {
  Eigen::Vector3d linear_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_rad_s = Eigen::Vector3d::Zero();
};

// Linear reflectance per channel (0..1), as the camera's colour filters see it.
using Albedo = Eigen::Vector3d;

struct Lighting {
  Eigen::Vector3d to_light_world = Eigen::Vector3d(-0.3, 0.2, -1.0).normalized();  // from above
  double ambient = 0.45;  // shading = ambient + diffuse * max(0, n . l)
  double diffuse = 0.75;
  double ball_specular = 0.03;  // Phong highlight on the balls (weak: matte celluloid)
  double ball_shininess = 20;
  // A second directional light (fill), 0 = off: shading += fill * max(0, n . l_fill).
  Eigen::Vector3d fill_to_light_world = Eigen::Vector3d(0.3, -0.2, -1.0).normalized();
  double fill = 0.0;
  Eigen::Vector3d colour = Eigen::Vector3d::Ones();  // light tint per channel
  double scale = 1.0;                                // overall brightness
};

// Sensor model (vision.md 5.3): DN10 = clip(g N_e / K + N(0, g^2 N_e / K^2 + sigma_r^2)
// + dark + fpn_column, 0, 1023), then the top 8 bits. N_e = radiance * exposure.
struct Sensor {
  vision::PixelFormat format = vision::PixelFormat::BayerRggb;  // or yuyv
  Eigen::Vector3d channel_gain{0.75, 1.0, 0.65};  // relative response of R, G, B filters
  double electrons_per_s = 1.2e6;  // a white surface with shading 1 on the green filter
  double exposure_s = 0.005;
  double analog_gain = 1.0;
  double electrons_per_dn10 = 10.0;  // K (full well ~10 000 e- at 1023 DN10)
  double read_noise_dn10 = 2.0;      // sigma_r: 2 DN10 = 0.5 DN8
  double dark_dn10 = 8.0;
  double column_fpn_dn10 = 2.0;  // sigma of the per-column offset (fixed per sensor)
  bool photon_noise = true;
  double psf_sigma_px = 1.0;  // Gaussian optical blur before Bayer sampling
  uint64_t sensor_seed = 1;   // the fixed-pattern noise of this sensor unit
};

enum class ClutterShape : uint8_t { Sphere, Disc, Rectangle, Triangle };

// A background object: a sphere, or a flat disc/rectangle/triangle facing `normal`.
struct ClutterObject {
  ClutterShape shape = ClutterShape::Rectangle;
  Eigen::Vector3d centre_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitX();  // flat shapes
  Eigen::Vector3d u_world = Eigen::Vector3d::UnitY();       // in-plane axis
  double size_u_m = 0.1, size_v_m = 0.1;                    // half sizes (radius: size_u)
  Albedo albedo = Albedo::Constant(0.5);
};

struct ClutterOptions {
  int count = 8;              // random objects placed in the camera's view
  double max_distance_m = 7;  // from the camera
  // With the marker visible: keep clutter out of the leader's image region (+margin)
  // and behind it, so detection rates measure the detector rather than occlusion luck.
  bool keep_out_leader = true;
  int keep_out_margin_px = 24;
  double orange_fraction = 0.6;  // of objects in orange-ish colours
};

struct Scene {
  camera::CameraModel camera = camera::CameraModel::reference();
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  Twist camera_twist;
  Eigen::Isometry3d world_from_leader = Eigen::Isometry3d::Identity();
  Twist leader_twist;
  // The follower's body (FRD), when known: only for the ground truth's relative pose.
  std::optional<Eigen::Isometry3d> world_from_follower;
  geometry::MarkerPattern pattern = geometry::MarkerPattern::paper();
  bool show_pattern = true;
  bool show_hull = true;
  bool show_room = true;
  Albedo ball_albedo{0.90, 0.38, 0.06};  // orange table-tennis ball
  Lighting lighting;
  Sensor sensor;
  ClutterOptions clutter;
  std::vector<ClutterObject> extra_clutter;  // placed explicitly, in addition
  // Extra rotor-guard rings on the leader (open cylinders about the body z axis, foam
  // coloured), e.g. one in front of a ball to occlude part of it (scenario_grid.hpp).
  struct GuardRing {
    Eigen::Vector3d centre_leader_m = Eigen::Vector3d::Zero();  // leader body (FRD)
    double radius_m = 0.10, half_height_m = 0.02;
  };
  std::vector<GuardRing> extra_guards;
  uint64_t seed = 1;  // clutter layout and temporal noise
  // Draw only this pixel rectangle (x0, y0, x1, y1, inclusive); the rest of the frame is
  // 0. Inside it every pixel is bit-identical to the full frame's (the far field is drawn
  // with the margins the blurs need, and the sensor noise of a pixel depends only on the
  // seed and the pixel's index). Ground truth is unchanged, except that a ball's
  // unoccluded fraction (and so `visible`) counts only its samples near the region.
  std::optional<Eigen::Vector4i> region_px;
  // false: skip the balls' ground truth (silhouettes over the exposure, the costliest
  // part of GroundTruth) for callers that know the truth already (the simulation).
  bool ball_ground_truth = true;
};

// Gravity (world NED +z: down) in the scene's camera frame: what the follower's IMU
// estimates, and what its pose step is given as "down".
inline Eigen::Vector3d down_in_camera(const Scene& s) {
  return s.world_from_camera.linear().transpose() * Eigen::Vector3d::UnitZ();
}

// The follower relative to the leader, as the pose module reports it.
struct RelativePose {
  Eigen::Vector3d follower_in_pattern_m{1.6, 0.0, 0.0};  // follower body origin
  double relative_yaw_rad = 0;  // follower yaw minus leader yaw (ZYX, world NED)
  double follower_roll_rad = 0, follower_pitch_rad = 0;
  double leader_roll_rad = 0, leader_pitch_rad = 0;
  // Motion over the exposure: follower and leader velocities (world) and body rates (FRD).
  Eigen::Vector3d follower_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d follower_rates_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d leader_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d leader_rates_rad_s = Eigen::Vector3d::Zero();
};

// Where the leader hovers in the room (world NED), facing north.
inline Eigen::Vector3d default_leader_position() {
  return {0.0, 0.0, -1.2};
}

// Fills the poses and twists of `scene` from a relative pose: leader at
// default_leader_position() (yaw 0), follower placed in the leader's pattern frame, the
// camera on the follower through `mount`.
void set_relative_pose(Scene* scene, const RelativePose& pose, const geometry::CameraMount& mount);

}  // namespace tandem::render
