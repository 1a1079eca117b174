#include "tandem/render/sphere_projection.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace tandem::render {

SphereSilhouette sphere_silhouette(const camera::CameraModel& cam, const Eigen::Vector3d& c,
                                   double r, int n) {
  SphereSilhouette s;
  if (!(c.z() > r * 1.0001)) return s;  // the cone must not reach the camera plane
  // Points x = (u, v, 1) on the cone satisfy x^T Q x = 0 with Q positive inside; use -Q so
  // that the 2x2 block is positive definite for an ellipse.
  const Eigen::Matrix3d q =
      -(c * c.transpose() - (c.squaredNorm() - r * r) * Eigen::Matrix3d::Identity());
  const Eigen::Matrix2d a = q.topLeftCorner<2, 2>();
  const Eigen::Vector2d b = q.topRightCorner<2, 1>();
  const double m = q(2, 2);
  const Eigen::Vector2d x0 = -a.ldlt().solve(b);
  const double kappa = x0.dot(a * x0) - m;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(a / kappa);
  const Eigen::Vector2d lam = eig.eigenvalues();  // ascending: major axis first
  if (!(lam(0) > 0)) return s;
  const Eigen::Vector2d semi(1.0 / std::sqrt(lam(0)), 1.0 / std::sqrt(lam(1)));
  const Eigen::Matrix2d v = eig.eigenvectors();
  s.ellipse_centre_n = x0;
  s.semi_axes_n = semi;
  s.ellipse_centre_px = cam.normalized_to_pixel(cam.distort(x0));
  // Distorted boundary polygon: shoelace area and centroid.
  double area2 = 0, cx = 0, cy = 0;
  double bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;
  Eigen::Vector2d prev;
  for (int i = 0; i <= n; ++i) {
    const double phi = 2.0 * M_PI * double(i % n) / double(n);
    const Eigen::Vector2d pn =
        x0 + v.col(0) * (semi(0) * std::cos(phi)) + v.col(1) * (semi(1) * std::sin(phi));
    const Eigen::Vector2d p = cam.normalized_to_pixel(cam.distort(pn));
    bx0 = std::min(bx0, p.x());
    by0 = std::min(by0, p.y());
    bx1 = std::max(bx1, p.x());
    by1 = std::max(by1, p.y());
    if (i > 0) {
      const double cr = prev.x() * p.y() - p.x() * prev.y();
      area2 += cr;
      cx += (prev.x() + p.x()) * cr;
      cy += (prev.y() + p.y()) * cr;
    }
    prev = p;
  }
  s.area_px2 = std::fabs(area2) / 2;
  s.centroid_px = Eigen::Vector2d(cx, cy) / (3.0 * area2);
  s.bbox_px = Eigen::Vector4d(bx0, by0, bx1, by1);
  s.valid = true;
  return s;
}

double ellipse_centre_bias_normalized(double theta, double r, double d) {
  const double a = std::asin(r / d);
  return 0.5 * (std::tan(theta + a) + std::tan(theta - a)) - std::tan(theta);
}

}  // namespace tandem::render
