// Perspective-three-point: the camera pose from three bearings of three known points.
// One interface over the solvers (docs/pose.md):
//   InscribedAngle          the primary solver: inscribed-angle circle, one unknown on
//                           its closed-form feasible set, the joined-branch residual as
//                           a quartic (Ferrari + Newton); no trigonometry.
//   InscribedAngleSampled   the same geometry solved by the sampled search of the
//                           reference (cosine-clustered samples, joined-branch path,
//                           Illinois); slow, kept as an independent cross-check.
//   LambdaTwist             Persson & Nordberg, ECCV 2018, re-implemented from the paper.
//   Ding                    Ding et al.'s adjoint solver, CVPR 2023, re-implemented from the
//                           paper (a self-written baseline, like LambdaTwist).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>

namespace tandem::pose {

// X_cam = R * X_pattern + t (metres). R is a rotation (orthonormal to ~1e-12).
struct P3PSolution {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

using P3PBearings = std::array<Eigen::Vector3d, 3>;  // camera frame; normalised inside
using P3PPoints = std::array<Eigen::Vector3d, 3>;    // pattern frame, metres
using P3PSolutions = std::array<P3PSolution, 4>;     // at most four real solutions

enum class P3PSolver { InscribedAngle, InscribedAngleSampled, LambdaTwist, Ding };

std::string_view to_string(P3PSolver solver);

// All real solutions with positive depths; returns how many were written to `out`
// (0..4, no duplicates). Degenerate input (coincident or non-finite bearings,
// collinear points) returns 0.
int solve_p3p(P3PSolver solver, const P3PBearings& bearings, const P3PPoints& points,
              P3PSolutions& out);

struct TrackingResult {
  int count = 0;         // solutions written to out
  bool tracked = false;  // true: out[0] continues `previous`; false: the full search ran
};

// Tracking entry point of the inscribed-angle solver: a few Newton steps from the
// previous frame's root (recovered from `previous`); falls back to the full search
// (all solutions) if they do not converge, leave the feasible set, or land on the
// other branch.
TrackingResult solve_p3p_tracking(const P3PBearings& bearings, const P3PPoints& points,
                                  const P3PSolution& previous, P3PSolutions& out);

}  // namespace tandem::pose
