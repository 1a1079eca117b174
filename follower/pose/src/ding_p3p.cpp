#include "tandem/pose/ding_p3p.hpp"

#include <cmath>

#include "p3p_common.hpp"
#include "tandem/pose/polynomial_roots.hpp"

namespace tandem::pose {

namespace {

// Cosines c_ij = y_i . y_j and squared sides a_ij, indexed by depth (0, 1, 2).
struct Pairs {
  double c[3][3];
  double a[3][3];
  void set(int i, int j, double cij, double aij) {
    c[i][j] = c[j][i] = cij;
    a[i][j] = a[j][i] = aij;
  }
};

// The adjugate of the symmetric C.
Eigen::Matrix3d adjugate(const Eigen::Matrix3d& C) {
  Eigen::Matrix3d B;
  B(0, 0) = C(1, 1) * C(2, 2) - C(1, 2) * C(1, 2);
  B(1, 1) = C(0, 0) * C(2, 2) - C(0, 2) * C(0, 2);
  B(2, 2) = C(0, 0) * C(1, 1) - C(0, 1) * C(0, 1);
  B(0, 1) = B(1, 0) = C(0, 2) * C(1, 2) - C(0, 1) * C(2, 2);
  B(0, 2) = B(2, 0) = C(0, 1) * C(1, 2) - C(0, 2) * C(1, 1);
  B(1, 2) = B(2, 1) = C(0, 1) * C(0, 2) - C(0, 0) * C(1, 2);
  return B;
}

// A degenerate symmetric C = l m^T + m l^T has adj(C) = -p p^T with p = l x m, and
// C + [p]_x = 2 m l^T: the rank-one matrix's largest entry's row is l, its column m.
// False if the lines are complex (adj(C) has a positive diagonal).
bool split_lines(const Eigen::Matrix3d& C, std::array<Eigen::Vector3d, 2>& lines) {
  const Eigen::Matrix3d B = adjugate(C);
  int i = 0;
  B.diagonal().cwiseAbs().maxCoeff(&i);
  if (B(i, i) > 0) return false;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  if (B(i, i) < 0) p = B.col(i) / std::sqrt(-B(i, i));
  Eigen::Matrix3d A = C;
  A(0, 1) -= p.z(), A(0, 2) += p.y(), A(1, 2) -= p.x();
  A(1, 0) += p.z(), A(2, 0) -= p.y(), A(2, 1) += p.x();
  int r = 0, c = 0;
  A.cwiseAbs().maxCoeff(&r, &c);
  lines[0] = A.row(r).transpose();
  lines[1] = A.col(c);
  return A(r, c) != 0;
}

DingPencil make_pencil(const Pairs& pr) {
  DingPencil out;
  const double c12 = pr.c[0][1], c13 = pr.c[0][2], c23 = pr.c[1][2];
  const double a12 = pr.a[0][1], a13 = pr.a[0][2], a23 = pr.a[1][2];
  out.D1 << a23, -a23 * c12, 0,          //
      -a23 * c12, a23 - a12, a12 * c23,  //
      0, a12 * c23, -a12;
  out.D2 << a23, 0, -a23 * c13,  //
      0, -a13, a13 * c23,        //
      -a23 * c13, a13 * c23, a23 - a13;
  // det(D1 + g D2) / (-a23), expanded symbolically (s_ij = 1 - c_ij^2).
  const double s12 = 1 - c12 * c12, s13 = 1 - c13 * c13, s23 = 1 - c23 * c23;
  const double t = 2 * (1 - c12 * c13 * c23);
  const double k3 = a13 * (a23 * s13 - a13 * s23);
  const double k2 =
      -2 * a12 * a13 * s23 + a12 * a23 * s13 - a13 * a13 * s23 + a13 * a23 * t - a23 * a23 * s13;
  const double k1 =
      -a12 * a12 * s23 - 2 * a12 * a13 * s23 + a12 * a23 * t + a13 * a23 * s12 - a23 * a23 * s12;
  const double k0 = a12 * (a23 * s12 - a12 * s23);
  out.cubic = {k0, k1, k2, k3};
  if (!(std::fabs(k3) > 0 || std::fabs(k0) > 0)) return out;
  // One real root; with a small leading coefficient the root of det(g D1 + D2) instead
  // (the reversed cubic), so that g stays bounded.
  out.swapped = std::fabs(k3) < std::fabs(k0);
  const CubicRoot root = out.swapped ? largest_root_monic_cubic_info(k1 / k0, k2 / k0, k3 / k0)
                                     : largest_root_monic_cubic_info(k2 / k3, k1 / k3, k0 / k3);
  out.g = root.x;
  out.only_real_root = root.only_real;
  out.C = out.swapped ? Eigen::Matrix3d(out.g * out.D1 + out.D2)
                      : Eigen::Matrix3d(out.D1 + out.g * out.D2);
  out.valid = std::isfinite(out.g) && split_lines(out.C, out.lines);
  return out;
}

// The unit bearings and the pairs' cosines and squared sides; false for degenerate input.
bool set_up(const P3PBearings& bearings, const P3PPoints& x, P3PBearings& y, Pairs& pr) {
  if (!detail::normalise(bearings, y)) return false;
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      pr.set(i, j, y[i].dot(y[j]), (x[i] - x[j]).squaredNorm());
      if (!(1.0 - pr.c[i][j] > 1e-15)) return false;
    }
  }
  return true;
}

}  // namespace

DingPencil ding_pencil(const P3PBearings& bearings, const P3PPoints& points) {
  P3PBearings y;
  Pairs pr;
  if (!set_up(bearings, points, y, pr)) return {};
  return make_pencil(pr);
}

namespace {

// The solutions on the line u . l = 0: with the depth k of the largest |u_k| eliminated,
// l = l_p (e_p + tau e_q - (r_p + r_q tau) e_k), r = u / u_k; the conic D gives
// q2 tau^2 + 2 q1 tau + q0 = 0 and the side a_pq the scale l_p^2 (tau^2 - 2 c_pq tau + 1).
// Returns false if the line meets the conic in no real point.
struct LineCut {
  const Pairs& pr;
  const Eigen::Matrix3d& D;
  const detail::DistanceSystem& sys;
  const detail::PatternBasis& basis;
  const P3PBearings& y;
  detail::DepthSet& depths;

  bool solve(const Eigen::Vector3d& u, P3PSolutions& out, int& count) const {
    int k = 0;
    u.cwiseAbs().maxCoeff(&k);
    if (!(u[k] != 0)) return false;
    const int p = k == 0 ? 1 : 0, q = k == 2 ? 1 : 2;
    const double rp = u[p] / u[k], rq = u[q] / u[k];
    const double dkk = D(k, k), dpk = D(p, k), dqk = D(q, k);
    const double q0 = D(p, p) - 2 * rp * dpk + rp * rp * dkk;
    const double q1 = D(p, q) - rq * dpk - rp * dqk + rp * rq * dkk;
    const double q2 = D(q, q) - 2 * rq * dqk + rq * rq * dkk;
    double disc = q1 * q1 - q2 * q0;
    if (disc < 0) {
      if (disc < -1e-10 * (q1 * q1 + std::fabs(q2 * q0))) return false;
      disc = 0;
    }
    const double big = -q1 - std::copysign(std::sqrt(disc), q1);
    const double tau[2] = {q2 != 0 ? big / q2 : -1.0, big != 0 ? q0 / big : -1.0};
    for (double tt : tau) {
      if (!(tt > 0)) continue;
      const double lp = std::sqrt(pr.a[p][q] / (tt * tt - 2 * pr.c[p][q] * tt + 1));
      double l[3];
      l[p] = lp, l[q] = tt * lp, l[k] = -(rp + rq * tt) * lp;
      if (!(l[k] > 0)) continue;
      // Gauss-Newton (here Newton, square system) as the in-tree Lambda Twist: <= 5 steps.
      const double res = sys.polish(l[0], l[1], l[2], 5);
      if (!(res < 1e-9) || !(l[0] > 0 && l[1] > 0 && l[2] > 0)) continue;
      if (!depths.insert(l[0], l[1], l[2])) continue;
      out[count++] = basis.pose(l[0] * y[0], l[1] * y[1], l[2] * y[2]);
    }
    return true;
  }
};

}  // namespace

int solve_ding(const P3PBearings& bearings, const P3PPoints& x, P3PSolutions& out) {
  P3PBearings y;
  Pairs pr;
  if (!set_up(bearings, x, y, pr)) return 0;
  detail::PatternBasis basis;
  if (!basis.init(x[0], x[1], x[2])) return 0;
  const DingPencil pencil = make_pencil(pr);
  if (!pencil.valid) return 0;
  // On the lines C = 0, so D1 = -g D2 (or g D1 = -D2): cut the larger of the two there.
  const bool use_d1 = pencil.swapped ? std::fabs(pencil.g) < 1.0 : std::fabs(pencil.g) >= 1.0;
  const detail::DistanceSystem sys{pr.c[0][1], pr.c[0][2], pr.c[1][2],
                                   pr.a[0][1], pr.a[0][2], pr.a[1][2]};
  detail::DepthSet depths;
  const LineCut cut{pr, use_d1 ? pencil.D1 : pencil.D2, sys, basis, y, depths};
  int count = 0;
  // With one real root of the cubic the conics meet in two real points and a complex
  // pair, and one line carries each: the second line is needed only if the first is the
  // complex one.
  if (cut.solve(pencil.lines[0], out, count) && pencil.only_real_root) return count;
  cut.solve(pencil.lines[1], out, count);
  return count;
}

}  // namespace tandem::pose
