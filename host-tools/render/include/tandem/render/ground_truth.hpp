// Ground truth of one rendered frame: the true relative pose and, per ball, the exact
// projection (sphere centre through CameraModel::project) and the silhouette (the cone
// tangent to the sphere cut by the image plane, then distorted), at mid-exposure and
// averaged over the exposure.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "tandem/render/scene.hpp"

namespace tandem::render {

struct BallTruth {
  const char* name = "";            // left, middle, right (as seen by the leader)
  Eigen::Vector3d centre_camera_m;  // mid-exposure
  double distance_m = 0;
  Eigen::Vector2d centre_px;          // CameraModel::project of the sphere centre
  Eigen::Vector2d ellipse_centre_px;  // centre of the undistorted silhouette ellipse, distorted
  Eigen::Vector2d silhouette_centroid_px;  // area centroid of the distorted silhouette
  Eigen::Vector2d exposure_centroid_px;    // the same, averaged over the exposure
  double radius_px = 0;                    // sqrt(silhouette area / pi)
  Eigen::Vector2d semi_axes_px;            // of the undistorted ellipse times f (major, minor)
  Eigen::Vector4d bbox_px;                 // x0, y0, x1, y1 of the silhouette over the exposure
  bool in_image = false;                   // silhouette inside the image over the whole exposure
  double unoccluded_fraction = 0;          // of the ball's samples that no nearer surface hid
  bool visible = false;  // in_image && unoccluded_fraction >= 0.99 (mast rods hide ~0.1 %)
};

struct GroundTruth {
  int width = 0, height = 0;
  vision::PixelFormat format = vision::PixelFormat::BayerRggb;
  uint64_t seed = 0;
  bool pattern_present = false;
  std::array<BallTruth, 3> balls;  // left, middle, right
  Eigen::Isometry3d camera_from_pattern = Eigen::Isometry3d::Identity();
  Eigen::Vector3d camera_in_pattern_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d follower_in_pattern_m = Eigen::Vector3d::Zero();  // needs the mount
  double relative_yaw_rad = 0;
  double exposure_s = 0;
  double psf_sigma_px = 0;
  double motion_blur_px = 0;  // largest image motion of a ball centre over the exposure
  int subframes = 1;
  int clutter_objects = 0;
  int visible_balls() const;
};

nlohmann::json to_json(const GroundTruth& truth);

}  // namespace tandem::render
