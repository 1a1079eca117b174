#include "tandem/camera/camera_model.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace tandem::camera {

CameraModel::CameraModel(const Intrinsics& intrinsics, const Distortion& distortion)
    : k_(intrinsics), d_(distortion) {}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& u) const {
  const double x = u.x(), y = u.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (d_.k1 + r2 * (d_.k2 + r2 * d_.k3));
  return {x * radial + 2 * d_.p1 * x * y + d_.p2 * (r2 + 2 * x * x),
          y * radial + d_.p1 * (r2 + 2 * y * y) + 2 * d_.p2 * x * y};
}

bool CameraModel::undistort(const Eigen::Vector2d& target, Eigen::Vector2d* out) const {
  // Newton on f(u) = distort(u) - target, from u = target; the analytic Jacobian
  // converges in a few steps even at the corners of a strongly barrelled lens.
  Eigen::Vector2d u = target;
  for (int it = 0; it < 30; ++it) {
    const double x = u.x(), y = u.y();
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (d_.k1 + r2 * (d_.k2 + r2 * d_.k3));
    const double dradial = d_.k1 + r2 * (2 * d_.k2 + 3 * d_.k3 * r2);  // d radial / d r2
    const Eigen::Vector2d f = distort(u) - target;
    if (f.squaredNorm() < 1e-28) {
      *out = u;
      return true;
    }
    Eigen::Matrix2d j;
    j(0, 0) = radial + 2 * x * x * dradial + 2 * d_.p1 * y + 6 * d_.p2 * x;
    j(0, 1) = 2 * x * y * dradial + 2 * d_.p1 * x + 2 * d_.p2 * y;
    j(1, 0) = 2 * x * y * dradial + 2 * d_.p1 * x + 2 * d_.p2 * y;
    j(1, 1) = radial + 2 * y * y * dradial + 6 * d_.p1 * y + 2 * d_.p2 * x;
    const double det = j.determinant();
    if (!std::isfinite(det) || std::fabs(det) < 1e-12) break;
    u -= j.inverse() * f;
  }
  *out = u;
  return (distort(u) - target).squaredNorm() < 1e-20;
}

Eigen::Vector2d CameraModel::normalized_to_pixel(const Eigen::Vector2d& d) const {
  return {k_.fx * d.x() + k_.cx, k_.fy * d.y() + k_.cy};
}

Eigen::Vector2d CameraModel::pixel_to_normalized(const Eigen::Vector2d& p) const {
  return {(p.x() - k_.cx) / k_.fx, (p.y() - k_.cy) / k_.fy};
}

bool CameraModel::project(const Eigen::Vector3d& p, Eigen::Vector2d* pixel) const {
  if (!(p.z() > 0)) return false;
  *pixel = normalized_to_pixel(distort({p.x() / p.z(), p.y() / p.z()}));
  return true;
}

Eigen::Vector3d CameraModel::pixel_to_bearing(const Eigen::Vector2d& pixel) const {
  Eigen::Vector2d u;
  undistort(pixel_to_normalized(pixel), &u);
  return Eigen::Vector3d(u.x(), u.y(), 1.0).normalized();
}

CameraModel CameraModel::reference() {
  Intrinsics k;  // defaults: 640x480, f = 600, centred
  Distortion d;
  d.k1 = -0.36;
  d.k2 = 0.15;
  d.p1 = 4.8e-4;
  d.p2 = -2.0e-4;
  return CameraModel(k, d);
}

}  // namespace tandem::camera
