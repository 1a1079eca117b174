#include "tandem/pose/lambda_twist_p3p.hpp"

#include <cmath>

#include "p3p_common.hpp"
#include "tandem/pose/polynomial_roots.hpp"

namespace tandem::pose {

namespace {

double det3(const Eigen::Vector3d& c0, const Eigen::Vector3d& c1, const Eigen::Vector3d& c2) {
  return c0.dot(c1.cross(c2));
}

// Unit eigenvector of the symmetric `m` for its simple eigenvalue `sigma`: the largest
// cross product of two rows of m - sigma I.
Eigen::Vector3d eigenvector(const Eigen::Matrix3d& m, double sigma) {
  Eigen::Matrix3d a = m;
  a.diagonal().array() -= sigma;
  const Eigen::Vector3d r0 = a.row(0), r1 = a.row(1), r2 = a.row(2);
  const Eigen::Vector3d c01 = r0.cross(r1), c02 = r0.cross(r2), c12 = r1.cross(r2);
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  const Eigen::Vector3d& best = n01 >= n02 ? (n01 >= n12 ? c01 : c12) : (n02 >= n12 ? c02 : c12);
  return best / std::sqrt(std::max(best.squaredNorm(), 1e-300));
}

}  // namespace

int solve_lambda_twist(const P3PBearings& bearings, const P3PPoints& x, P3PSolutions& out) {
  P3PBearings y;
  if (!detail::normalise(bearings, y)) return 0;
  detail::PatternBasis basis;
  if (!basis.init(x[0], x[1], x[2])) return 0;
  const double b12 = y[0].dot(y[1]), b13 = y[0].dot(y[2]), b23 = y[1].dot(y[2]);
  const double a12 = (x[0] - x[1]).squaredNorm();
  const double a13 = (x[0] - x[2]).squaredNorm();
  const double a23 = (x[1] - x[2]).squaredNorm();
  if (!(1.0 - b12 > 1e-15 && 1.0 - b13 > 1e-15 && 1.0 - b23 > 1e-15)) return 0;

  // Lambda^T M_ij Lambda = a_ij with M_ij the Gram form of bearings i, j. Eliminating the
  // right-hand sides: D1 = a23 M12 - a12 M23, D2 = a23 M13 - a13 M23, both homogeneous.
  Eigen::Matrix3d D1, D2;
  D1 << a23, -a23 * b12, 0,              //
      -a23 * b12, a23 - a12, a12 * b23,  //
      0, a12 * b23, -a12;
  D2 << a23, 0, -a23 * b13,  //
      0, -a13, a13 * b23,    //
      -a23 * b13, a13 * b23, a23 - a13;

  // det(D1 + g D2) = k3 g^3 + k2 g^2 + k1 g + k0, expanded by columns.
  const Eigen::Vector3d p0 = D1.col(0), p1 = D1.col(1), p2 = D1.col(2);
  const Eigen::Vector3d q0 = D2.col(0), q1 = D2.col(1), q2 = D2.col(2);
  const double k3 = det3(q0, q1, q2);
  const double k2 = det3(p0, q1, q2) + det3(q0, p1, q2) + det3(q0, q1, p2);
  const double k1 = det3(q0, p1, p2) + det3(p0, q1, p2) + det3(p0, p1, q2);
  const double k0 = det3(p0, p1, p2);

  // A real root g whose degenerate conic D0 = D1 + g D2 is a pair of real planes: its
  // two non-zero eigenvalues have opposite signs (sum of principal minors < 0). The
  // largest root is tried first; the others only when it is not such a pair.
  double roots[3];
  int nroots = 0;
  if (std::fabs(k3) > 1e-14 * (std::fabs(k2) + std::fabs(k1) + std::fabs(k0))) {
    nroots = solve_monic_cubic(k2 / k3, k1 / k3, k0 / k3, roots);
  } else if (std::fabs(k2) > 0) {
    nroots = solve_monic_quadratic(k1 / k2, k0 / k2, roots);
  }
  double g = 0, sigma1 = 0, sigma2 = 0;
  Eigen::Matrix3d D0;
  bool found = false;
  for (int r = 0; r < nroots && !found; ++r) {
    g = roots[r];
    D0 = D1 + g * D2;
    const double tr = D0.trace();
    const double minors = D0(0, 0) * D0(1, 1) - D0(0, 1) * D0(0, 1) + D0(0, 0) * D0(2, 2) -
                          D0(0, 2) * D0(0, 2) + D0(1, 1) * D0(2, 2) - D0(1, 2) * D0(1, 2);
    if (!(minors < 0)) continue;
    const double root = std::sqrt(0.25 * tr * tr - minors);
    sigma1 = 0.5 * tr + std::copysign(root, tr);  // the larger in magnitude
    sigma2 = minors / sigma1;                     // sigma1 sigma2 = minors
    found = true;
  }
  if (!found) return 0;
  const Eigen::Vector3d e1 = eigenvector(D0, sigma1);
  const Eigen::Vector3d e2 = eigenvector(D0, sigma2);
  const double s = std::sqrt(-sigma2 / sigma1);

  // On each plane D1 = -g D2; cut whichever of the two is larger there.
  const Eigen::Matrix3d& Dc = std::fabs(g) >= 1.0 ? D1 : D2;
  // S = M12 + M13 + M23 is positive definite unless the bearings coincide: a scale
  // equation that always has a real solution.
  Eigen::Matrix3d S;
  S << 2, -b12, -b13,  //
      -b12, 2, -b23,   //
      -b13, -b23, 2;
  const double a_sum = a12 + a13 + a23;
  detail::DistanceSystem sys{b12, b13, b23, a12, a13, a23};

  int count = 0;
  detail::DepthSet depths;
  for (int sign : {-1, +1}) {
    // (e1 . Lambda) = sign s (e2 . Lambda): the plane with normal e1 - sign s e2.
    const Eigen::Vector3d n = e1 - sign * s * e2;
    int kk = 0;
    n.cwiseAbs().maxCoeff(&kk);
    const int kp = kk == 0 ? 1 : 0, kq = kk == 2 ? 1 : 2;
    // Lambda = alpha g1 + beta g0 with lambda_k eliminated.
    Eigen::Vector3d g1 = Eigen::Vector3d::Unit(kp), g0 = Eigen::Vector3d::Unit(kq);
    g1[kk] = -n[kp] / n[kk];
    g0[kk] = -n[kq] / n[kk];
    const double c2 = g1.dot(Dc * g1), c1 = g1.dot(Dc * g0), c0 = g0.dot(Dc * g0);
    double disc = c1 * c1 - c2 * c0;
    if (disc < 0) {
      if (disc < -1e-10 * (c1 * c1 + std::fabs(c2 * c0))) continue;
      disc = 0;
    }
    const double sq = std::sqrt(disc);
    double alpha[2], beta[2];
    if (std::fabs(c2) >= std::fabs(c0)) {
      if (c2 == 0) continue;
      const double big = -c1 - std::copysign(sq, c1);
      alpha[0] = big / c2, beta[0] = 1;
      alpha[1] = big != 0 ? c0 / big : 0, beta[1] = 1;
    } else {
      const double big = -c1 - std::copysign(sq, c1);
      alpha[0] = 1, beta[0] = big / c0;
      alpha[1] = 1, beta[1] = big != 0 ? c2 / big : 0;
    }
    for (int r = 0; r < 2; ++r) {
      Eigen::Vector3d lam = alpha[r] * g1 + beta[r] * g0;
      const double q = lam.dot(S * lam);
      if (!(q > 0)) continue;
      lam *= std::sqrt(a_sum / q);
      if (lam.x() < 0 && lam.y() < 0 && lam.z() < 0) lam = -lam;
      if (!(lam.x() > 0 && lam.y() > 0 && lam.z() > 0)) continue;
      double l1 = lam.x(), l2 = lam.y(), l3 = lam.z();
      const double res = sys.polish(l1, l2, l3, 5);
      if (!(res < 1e-9) || !(l1 > 0 && l2 > 0 && l3 > 0)) continue;
      if (!depths.insert(l1, l2, l3)) continue;
      out[count++] = basis.pose(l1 * y[0], l2 * y[1], l3 * y[2]);
    }
  }
  return count;
}

}  // namespace tandem::pose
