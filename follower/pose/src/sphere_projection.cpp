#include "tandem/pose/sphere_projection.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace tandem::pose {

Eigen::Vector2d sphere_image_centre(const Eigen::Vector2d& centre, double rho_rad) {
  const double t = centre.norm();
  if (!(t > 0)) return centre;
  const double tau = std::tan(rho_rad) * std::tan(rho_rad);
  const double xc = t * (1 + tau) / (1 - t * t * tau);
  return centre * (xc / t);
}

Eigen::Vector2d sphere_centre_from_image_centre(const Eigen::Vector2d& image_centre,
                                                double rho_rad) {
  const double xc = image_centre.norm();
  if (!(xc > 0)) return image_centre;
  const double tau = std::tan(rho_rad) * std::tan(rho_rad);
  const double t = 2 * xc / ((1 + tau) + std::sqrt((1 + tau) * (1 + tau) + 4 * xc * xc * tau));
  return image_centre * (t / xc);
}

namespace {

// cos and sin of the 32 ray angles around the cone.
struct RayTable {
  std::array<double, 32> c{}, s{};
  RayTable() {
    for (int k = 0; k < 32; ++k)
      c[k] = std::cos(2 * M_PI * k / 32), s[k] = std::sin(2 * M_PI * k / 32);
  }
};
const RayTable kRays;

// The extreme of samples v (cyclic) refined by the parabola through its neighbours.
double refined_max(const std::array<double, 32>& v) {
  int k = 0;
  for (int i = 1; i < 32; ++i) {
    if (v[i] > v[k]) k = i;
  }
  const double a = v[(k + 31) % 32], b = v[k], c = v[(k + 1) % 32];
  const double den = a - 2 * b + c;
  if (!(den < 0)) return b;
  const double off = 0.5 * (a - c) / den;  // in samples, |off| <= 1/2
  return b - 0.25 * (a - c) * off;
}

}  // namespace

Eigen::Vector2d blob_centre_px(const camera::CameraModel& camera, const Eigen::Vector3d& centre_cam,
                               double radius_m, BlobCentre kind) {
  const double d = centre_cam.norm();
  const Eigen::Vector3d a = centre_cam / d;
  const double rho = std::asin(std::min(1.0, radius_m / d));
  const Eigen::Vector3d e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  const double cr = std::cos(rho), sr = std::sin(rho);
  std::array<double, 32> x{}, y{}, nx{}, ny{};
  const Eigen::Vector3d u = sr * e1, v = sr * e2, axis = cr * a;
  for (int k = 0; k < 32; ++k) {
    const Eigen::Vector3d ray = axis + kRays.c[k] * u + kRays.s[k] * v;
    Eigen::Vector2d px;
    if (!camera.project(ray, &px)) return Eigen::Vector2d(NAN, NAN);  // cone behind the lens
    x[k] = px.x(), y[k] = px.y(), nx[k] = -px.x(), ny[k] = -px.y();
  }
  if (kind == BlobCentre::BoundingBox) {
    return {0.5 * (refined_max(x) - refined_max(nx)), 0.5 * (refined_max(y) - refined_max(ny))};
  }
  // Area centroid of the 32-gon (shoelace); the boundary is smooth and nearly
  // symmetric, so the polygon's centroid matches the curve's to second order.
  double area = 0, cx = 0, cy = 0;
  for (int k = 0; k < 32; ++k) {
    const int j = (k + 1) % 32;
    const double w = x[k] * y[j] - x[j] * y[k];
    area += w, cx += (x[k] + x[j]) * w, cy += (y[k] + y[j]) * w;
  }
  return {cx / (3 * area), cy / (3 * area)};
}

}  // namespace tandem::pose
