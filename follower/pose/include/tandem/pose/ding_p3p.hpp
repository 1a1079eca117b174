// Ding et al.'s adjoint P3P solver (Y. Ding, J. Yang, V. Larsson, C. Olsson, K. Astrom,
// "Revisiting the P3P Problem", CVPR 2023), re-implemented from the paper's description
// (docs/pose.md §4.2); not the authors' code, a self-written baseline. The depths l
// satisfy two homogeneous conics D1, D2; one real root g of det(D1 + g D2) = 0 gives a
// degenerate conic, a pair of lines, split through its adjugate without an
// eigen-decomposition; each line cut with a conic gives a quadratic in a depth ratio, the
// scale follows from a side; Gauss-Newton on the three distance equations refines.
#pragma once

#include <Eigen/Core>
#include <array>

#include "tandem/pose/p3p.hpp"

namespace tandem::pose {

// P3PSolver::Ding.
int solve_ding(const P3PBearings& bearings, const P3PPoints& points, P3PSolutions& out);

// The solver's intermediate results, for tests: the conics in (l1, l2, l3)
// D1 = a23 M12 - a12 M23 and D2 = a23 M13 - a13 M23 (M_ij the quadratic form of
// l_i^2 + l_j^2 - 2 c_ij l_i l_j), the cubic det(D1 + g D2) / (-a23) = sum cubic[k] g^k, the
// degenerate member C = D1 + g D2 (or g D1 + D2 when `swapped`, the cubic's leading
// coefficient being small) and its two lines: C ~ lines[0] lines[1]^T + lines[1] lines[0]^T.
struct DingPencil {
  bool valid = false;  // false for degenerate input or a pair of complex lines
  Eigen::Matrix3d D1, D2, C;
  std::array<double, 4> cubic{};  // constant term first
  double g = 0;
  bool swapped = false;
  bool only_real_root = false;  // the cubic has one real root: one line carries the solutions
  std::array<Eigen::Vector3d, 2> lines;
};
DingPencil ding_pencil(const P3PBearings& bearings, const P3PPoints& points);

}  // namespace tandem::pose
