// Helpers shared by the P3P tests: errors against the truth and a validity check that
// every returned solution must pass (no garbage).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "tandem/pose/p3p.hpp"

namespace tandem::pose::test {

inline Eigen::Vector3d centre_of(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  return -(R.transpose() * t);
}

struct Match {
  int index = -1;
  double position_m = 1e300;  // camera centre error, pattern frame
  double rotation = 1e300;    // Frobenius norm of R - R_true
};

// The solution closest to the truth.
inline Match closest(const P3PSolutions& s, int n, const Eigen::Matrix3d& R,
                     const Eigen::Vector3d& t) {
  Match m;
  for (int k = 0; k < n; ++k) {
    const double p = (centre_of(s[k].R, s[k].t) - centre_of(R, t)).norm();
    const double r = (s[k].R - R).norm();
    if (p + r < m.position_m + m.rotation) m = {k, p, r};
  }
  return m;
}

// A proper rotation, finite, every point in front along its own bearing.
inline bool valid(const P3PSolution& s, const P3PBearings& b, const P3PPoints& p,
                  double tol = 1e-6) {
  if (!s.R.allFinite() || !s.t.allFinite()) return false;
  if ((s.R.transpose() * s.R - Eigen::Matrix3d::Identity()).norm() > tol) return false;
  if (std::fabs(s.R.determinant() - 1.0) > tol) return false;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d x = s.R * p[i] + s.t;
    if (!(x.norm() > 0)) return false;
    if ((x.normalized() - b[i].normalized()).norm() > tol) return false;
  }
  return true;
}

}  // namespace tandem::pose::test
