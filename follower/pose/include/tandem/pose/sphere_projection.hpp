// Where a ball's image centre lies relative to the projection of the ball's centre
// (vision.md 5.5, docs/pose.md 5.3).
//
// Pinhole: the tangent cone of a sphere with angular radius rho whose centre is theta
// off the optical axis cuts the image plane in an ellipse whose major axis is radial,
// from tan(theta - rho) to tan(theta + rho); its centre sits at
//   x_c = (tan(theta + rho) + tan(theta - rho)) / 2 = T (1 + tau) / (1 - T^2 tau),
// T = tan theta, tau = tan^2 rho: outward by about rho^2 T (1 + T^2) (0.4 px at 0.5 m).
//
// Through a barrel lens the silhouette's outer side is compressed more than its inner
// side, which pulls the blob centre back in: with the reference lens (k1 = -0.36) the
// bounding-box centre is within 0.06 px of the centre's projection at 0.5 m (0.13 px at
// 0.3 m), and the pinhole formula would over-correct tenfold. The estimator therefore models the
// blob centre through the camera model (blob_centre_px).
#pragma once

#include <Eigen/Core>

#include "tandem/camera/camera_model.hpp"

namespace tandem::pose {

// Normalised (undistorted) coordinates of the ellipse centre for a sphere centre at
// normalised coordinates `centre` and angular radius `rho_rad` (asin(radius / distance)).
Eigen::Vector2d sphere_image_centre(const Eigen::Vector2d& centre, double rho_rad);

// The inverse: the sphere centre's normalised coordinates from the ellipse centre's,
// solving x_c tau T^2 + (1 + tau) T - x_c = 0 for T in closed form.
Eigen::Vector2d sphere_centre_from_image_centre(const Eigen::Vector2d& image_centre,
                                                double rho_rad);

// Which centre the detector reports for a blob.
enum class BlobCentre {
  BoundingBox,  // the centre of its bounding box (the paper's)
  Centroid,     // its area centroid
};

// The pixel a detector reports for a ball of radius `radius_m` centred at `centre_cam`
// (camera frame, metres): the silhouette (the tangent cone's rays) through the camera
// model, from 32 rays; bounding-box extremes refined by a parabola through the extreme
// ray and its neighbours. Within 1e-3 px (bounding box) and 2e-3 px (centroid) of a
// 20 000-ray reference from 0.3 m.
Eigen::Vector2d blob_centre_px(const camera::CameraModel& camera, const Eigen::Vector3d& centre_cam,
                               double radius_m, BlobCentre kind);

}  // namespace tandem::pose
