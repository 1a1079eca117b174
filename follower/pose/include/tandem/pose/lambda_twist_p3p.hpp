// Lambda Twist P3P (M. Persson, K. Nordberg, "Lambda Twist: An Accurate Fast Robust
// Perspective Three Point (P3P) Solver", ECCV 2018), implemented from the paper's
// description (docs/pose.md §4.1): the depths Lambda satisfy two homogeneous quadrics
// D1, D2; one real root of det(D1 + g D2) = 0 gives a degenerate member, a pair of
// planes; each plane cuts D1 (or D2) in two lines; the scale follows from a side
// length; Gauss-Newton on the three distance equations refines the depths.
#pragma once

#include "tandem/pose/p3p.hpp"

namespace tandem::pose {

// P3PSolver::LambdaTwist.
int solve_lambda_twist(const P3PBearings& bearings, const P3PPoints& points, P3PSolutions& out);

}  // namespace tandem::pose
