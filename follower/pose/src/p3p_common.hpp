// Pieces shared by the P3P solvers: input normalisation, the pose from three
// camera-frame points, the distance-residual check with a Newton polish, and the
// output list without duplicates. Private to tandem_pose.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "tandem/pose/p3p.hpp"

namespace tandem::pose::detail {

// Unit bearings; false if a bearing is zero or not finite.
inline bool normalise(const P3PBearings& in, P3PBearings& out) {
  for (int k = 0; k < 3; ++k) {
    const double n2 = in[k].squaredNorm();
    if (!(n2 > 1e-300) || !std::isfinite(n2)) return false;
    out[k] = in[k] / std::sqrt(n2);
  }
  return true;
}

// The pose from the camera-frame positions of the points i, j, n, given the inverse of
// the pattern's [Pj - Pi, Pn - Pi, (Pj - Pi) x (Pn - Pi)] and Pi. Exact rotation when the
// camera triangle is congruent to the pattern triangle (as a P3P solution is).
inline P3PSolution pose_from_basis(const Eigen::Matrix3d& inverse, const Eigen::Vector3d& pi,
                                   const Eigen::Vector3d& xi, const Eigen::Vector3d& xj,
                                   const Eigen::Vector3d& xn) {
  const Eigen::Vector3d q1 = xj - xi, q2 = xn - xi;
  const Eigen::Vector3d q3 = q1.cross(q2);
  P3PSolution s;
  s.R.noalias() = q1 * inverse.row(0) + q2 * inverse.row(1) + q3 * inverse.row(2);
  s.t = xi - s.R * pi;
  return s;
}

// The pattern triangle in the solver's order (i, j, n): the inverse of the matrix
// [Pj - Pi, Pn - Pi, (Pj - Pi) x (Pn - Pi)], so that R = [q1 q2 q3] * inverse maps the
// same construction on the camera-frame points.
struct PatternBasis {
  Eigen::Vector3d pi;
  Eigen::Matrix3d inverse;

  // False for collinear or non-finite points.
  bool init(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j, const Eigen::Vector3d& p_n) {
    const Eigen::Vector3d p1 = p_j - p_i, p2 = p_n - p_i;
    const Eigen::Vector3d p3 = p1.cross(p2);
    const double det = p3.squaredNorm();
    if (!(det > 1e-12 * p1.squaredNorm() * p2.squaredNorm()) || !std::isfinite(det)) return false;
    const double inv = 1.0 / det;
    inverse.row(0) = p2.cross(p3).transpose() * inv;
    inverse.row(1) = p3.cross(p1).transpose() * inv;
    inverse.row(2) = p3.transpose() * inv;
    pi = p_i;
    return true;
  }

  // Camera-frame positions of the points i, j, n to the pose (pose_from_basis).
  P3PSolution pose(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj,
                   const Eigen::Vector3d& xn) const {
    return pose_from_basis(inverse, pi, xi, xj, xn);
  }
};

// The three P3P distance equations for depths (di, dj, dn) along unit bearings with
// cosines cij, cin, cjn and squared sides sij, sin, sjn.
struct DistanceSystem {
  double cij = 0, cin = 0, cjn = 0;
  double sij = 1, sin = 1, sjn = 1;
  double wij = 1, win = 1, wjn = 1;  // 1 / s..: residuals relative to their sides

  DistanceSystem() = default;
  DistanceSystem(double c_ij, double c_in, double c_jn, double s_ij, double s_in, double s_jn)
      : cij(c_ij), cin(c_in), cjn(c_jn), sij(s_ij), sin(s_in), sjn(s_jn) {
    const double inv = 1.0 / (s_ij * s_in * s_jn);
    wij = s_in * s_jn * inv, win = s_ij * s_jn * inv, wjn = s_ij * s_in * inv;
  }
  // With the weights precomputed (the values the constructor above computes).
  DistanceSystem(double c_ij, double c_in, double c_jn, double s_ij, double s_in, double s_jn,
                 double w_ij, double w_in, double w_jn)
      : cij(c_ij),
        cin(c_in),
        cjn(c_jn),
        sij(s_ij),
        sin(s_in),
        sjn(s_jn),
        wij(w_ij),
        win(w_in),
        wjn(w_jn) {}

  // Largest residual relative to its squared side.
  double residual(double di, double dj, double dn) const {
    const double r1 = di * di + dj * dj - 2 * cij * di * dj - sij;
    const double r2 = di * di + dn * dn - 2 * cin * di * dn - sin;
    const double r3 = dj * dj + dn * dn - 2 * cjn * dj * dn - sjn;
    return std::max({std::fabs(r1) * wij, std::fabs(r2) * win, std::fabs(r3) * wjn});
  }

  // Newton on the square system; the solutions of P3P are isolated, so this converges
  // quadratically from the ~sqrt(eps) estimates of a near-double polynomial root.
  // Stops when the step is below 1e-14 of the depths or stops helping. Returns the
  // final relative residual.
  double polish(double& di, double& dj, double& dn, int iterations) const {
    double r1 = di * di + dj * dj - 2 * cij * di * dj - sij;
    double r2 = di * di + dn * dn - 2 * cin * di * dn - sin;
    double r3 = dj * dj + dn * dn - 2 * cjn * dj * dn - sjn;
    double res = std::max({std::fabs(r1) * wij, std::fabs(r2) * win, std::fabs(r3) * wjn});
    for (int it = 0; it < iterations && res > 1e-16; ++it) {
      // J = [[a, b, 0], [c, 0, e], [0, g, h]] (rows: equations ij, in, jn).
      const double a = di - cij * dj, b = dj - cij * di;
      const double c = di - cin * dn, e = dn - cin * di;
      const double g = dj - cjn * dn, h = dn - cjn * dj;
      const double det = 2.0 * (-a * e * g - b * c * h);  // det(J) / 4, J = 2 [...]
      if (!(std::fabs(det) > 0)) break;
      const double inv = 1.0 / det;
      // Cramer on 2 [...] step = r.
      const double sx = (r1 * (-e * g) - b * (r2 * h - e * r3)) * inv;
      const double sy = (a * (r2 * h - e * r3) - r1 * (c * h)) * inv;
      const double sz = (a * (-g * r2) - b * (c * r3) + r1 * (c * g)) * inv;
      const double ndi = di - sx, ndj = dj - sy, ndn = dn - sz;
      const double n1 = ndi * ndi + ndj * ndj - 2 * cij * ndi * ndj - sij;
      const double n2 = ndi * ndi + ndn * ndn - 2 * cin * ndi * ndn - sin;
      const double n3 = ndj * ndj + ndn * ndn - 2 * cjn * ndj * ndn - sjn;
      const double nres = std::max({std::fabs(n1) * wij, std::fabs(n2) * win, std::fabs(n3) * wjn});
      if (!(nres < res)) break;
      di = ndi, dj = ndj, dn = ndn, r1 = n1, r2 = n2, r3 = n3, res = nres;
      if (std::fabs(sx) + std::fabs(sy) + std::fabs(sz) <= 1e-14 * (di + dj + dn)) break;
    }
    return res;
  }
};

// Accepted depth triples, to drop repeated roots before building their poses.
struct DepthSet {
  int count = 0;
  double d[4][3];
  // False if (di, dj, dn) equals one already held (or the set is full); else adds it.
  bool insert(double di, double dj, double dn) {
    const double tol = 1e-9 * (di + dj + dn);
    for (int k = 0; k < count; ++k) {
      if (std::fabs(d[k][0] - di) + std::fabs(d[k][1] - dj) + std::fabs(d[k][2] - dn) < tol) {
        return false;
      }
    }
    if (count == 4) return false;
    d[count][0] = di, d[count][1] = dj, d[count][2] = dn;
    ++count;
    return true;
  }
};

}  // namespace tandem::pose::detail
