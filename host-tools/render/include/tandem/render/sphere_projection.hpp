// Exact image of a sphere: the cone of rays tangent to it cuts the normalised image plane
// in an ellipse (Q = c c^T - (|c|^2 - r^2) I), whose centre lies outward of the
// projected sphere centre by about f rho^2 tan(theta) sec^2(theta) (vision.md 5.5). With
// lens distortion the silhouette is the distorted ellipse, measured here as a polygon.
#pragma once

#include <Eigen/Core>

#include "tandem/camera/camera_model.hpp"

namespace tandem::render {

struct SphereSilhouette {
  bool valid = false;                 // sphere entirely in front of the camera
  Eigen::Vector2d ellipse_centre_n;   // undistorted normalised coordinates
  Eigen::Vector2d semi_axes_n;        // major, minor (normalised units)
  Eigen::Vector2d ellipse_centre_px;  // the ellipse centre through the distortion
  Eigen::Vector2d centroid_px;        // area centroid of the distorted silhouette
  double area_px2 = 0;
  Eigen::Vector4d bbox_px;  // x0, y0, x1, y1
};

SphereSilhouette sphere_silhouette(const camera::CameraModel& camera,
                                   const Eigen::Vector3d& centre_camera_m, double radius_m,
                                   int boundary_samples = 256);

// The bias of the undistorted ellipse centre from the projected sphere centre, along the
// radial direction, for a pinhole camera: ((tan(theta + a) + tan(theta - a)) / 2 - tan theta)
// in normalised units, theta the off-axis angle of the centre, a = asin(r / d).
double ellipse_centre_bias_normalized(double off_axis_rad, double radius_m, double distance_m);

}  // namespace tandem::render
