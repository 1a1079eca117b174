// Pinhole camera with OpenCV/ROS "plumb_bob" radial-tangential distortion: the one
// camera model shared by the renderer, the detector's users and the pose solver.
// Camera frame (OpenCV): x right, y down, z along the optical axis; pixels with
// (0, 0) at the centre of the top-left pixel.
#pragma once

#include <Eigen/Core>
#include <string>

namespace tandem::camera {

struct Intrinsics {
  int width = 640;    // px
  int height = 480;   // px
  double fx = 600;    // px
  double fy = 600;    // px
  double cx = 319.5;  // px
  double cy = 239.5;  // px
};

// x_d = x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2), likewise y.
struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
};

class CameraModel {
 public:
  CameraModel() = default;
  CameraModel(const Intrinsics& intrinsics, const Distortion& distortion);

  const Intrinsics& intrinsics() const { return k_; }
  const Distortion& distortion() const { return d_; }

  // Normalised (x/z, y/z) coordinates through the lens distortion.
  Eigen::Vector2d distort(const Eigen::Vector2d& undistorted) const;
  // Inverse of distort() by Newton iteration; accurate to 1e-12 inside the image.
  // Returns false (and the best estimate) if it did not converge.
  bool undistort(const Eigen::Vector2d& distorted, Eigen::Vector2d* undistorted) const;

  Eigen::Vector2d normalized_to_pixel(const Eigen::Vector2d& distorted) const;
  Eigen::Vector2d pixel_to_normalized(const Eigen::Vector2d& pixel) const;

  // Camera-frame point to pixel; false if the point is not in front of the camera.
  bool project(const Eigen::Vector3d& p_cam, Eigen::Vector2d* pixel) const;
  // Pixel to unit bearing in the camera frame (distortion removed).
  Eigen::Vector3d pixel_to_bearing(const Eigen::Vector2d& pixel) const;

  // The reference camera of the tests and simulation: 640x480, f = 600 px
  // (Firefly MV, 6 um pixels, 3.6 mm lens), k1 = -0.36, k2 = 0.15 (an M12 lens).
  static CameraModel reference();

 private:
  Intrinsics k_;
  Distortion d_;
};

// Parses a ROS/OpenCV camera_info YAML document (image_width, image_height,
// camera_matrix, distortion_model plumb_bob, distortion_coefficients). Throws
// std::runtime_error starting with `source` (e.g. the file name) on malformed input.
CameraModel parse_camera_info_yaml(const std::string& yaml_text, const std::string& source);

}  // namespace tandem::camera
