// Inscribed-angle P3P (derivation: docs/pose.md §3). The camera centre P sees the chord
// between points i and j under the apex angle gamma, so it lies on the inscribed-angle
// circle over that chord; its position on the circle is the single unknown, written
// trig-free as the depth ratio k = d_j / d_i (= cos gamma - sin gamma cot theta for
// the arc angle theta). The third point n gives two branches d_n = d_i (cos a +- sqrt
// E(k)), real on the closed-form feasible set E(k) >= 0, and the residual of the last
// triangle on the joined branches is F+ F- = G(k), a quartic.
#pragma once

#include <array>

#include "tandem/pose/p3p.hpp"

namespace tandem::pose {

// Which chord carries the inscribed-angle circle: the apex n is the vertex whose two
// sides differ most. Over the base of an isosceles triangle every symmetric view makes
// both branches vanish at the same k (a double root of G); the paper's 22 x 10 cm
// pattern is isosceles at the middle ball, so its chord is left-middle or middle-right.
struct InscribedAngleChord {
  int i = 0, j = 2, n = 1;
};
InscribedAngleChord choose_inscribed_angle_chord(const P3PPoints& points);

// The closed-form feasible set on k > 0, as up to two intervals [lo, hi] (hi may be
// +infinity): E(k) = (a^2/c^2)(k^2 - 2k cos gamma + 1) - sin^2 alpha >= 0.
struct FeasibleSet {
  InscribedAngleChord chord;
  int count = 0;
  std::array<double, 2> lo{}, hi{};
};
FeasibleSet inscribed_angle_feasible_set(const P3PBearings& bearings, const P3PPoints& points);

// Everything the solver needs that depends on the pattern alone: the chord, the sides
// and their ratios, the distance equations' weights and the basis that turns depths into
// a pose. The follower's marker pattern is fixed, so this can be computed once instead of
// in every solve. `valid` is false for collinear or non-finite points.
struct InscribedAnglePattern {
  InscribedAngleChord chord;
  bool valid = false;
  Eigen::Vector3d pi = Eigen::Vector3d::Zero();                                // point i
  Eigen::Vector3d pj = Eigen::Vector3d::Zero(), pn = Eigen::Vector3d::Zero();  // points j, n
  Eigen::Matrix3d basis = Eigen::Matrix3d::Identity();  // inverse of [Pj-Pi, Pn-Pi, cross]
  double c = 0, c2 = 0, a2 = 0, b2 = 0;                 // |Pi Pj|, its square, |Pi Pn|^2, |Pn Pj|^2
  double abar = 0, rho = 0;                             // a^2 / c^2, (a^2 - b^2) / c^2
  double w_ij = 1, w_in = 1, w_jn = 1;                  // 1 / squared side, per equation
};
InscribedAnglePattern inscribed_angle_pattern(const P3PPoints& points);

// The primary solver (P3PSolver::InscribedAngle): the pattern's constants computed here,
// then the overload below.
int solve_inscribed_angle(const P3PBearings& bearings, const P3PPoints& points, P3PSolutions& out);
// The same solver on a precomputed pattern: bit-identical solutions, less work per solve.
int solve_inscribed_angle(const P3PBearings& bearings, const InscribedAnglePattern& pattern,
                          P3PSolutions& out);

// How far each root is refined. The defaults are solve_inscribed_angle's; bench_p3p
// measures the others (docs/pose.md §8.2: the error after each step).
struct IaRefinement {
  int quartic_newton_steps = 1;  // on G, after Ferrari
  double polish_above = 1e-11;   // relative distance residual above which the depths are polished
  int polish_steps = 4;          // at most, 3-D Newton on the distance equations
};
// The solver with a given refinement (the defaults give the overload above's solutions).
int solve_inscribed_angle(const P3PBearings& bearings, const InscribedAnglePattern& pattern,
                          const IaRefinement& refinement, P3PSolutions& out);

// Tracking (solve_p3p_tracking): the previous frame's root k0 = d_j / d_i and branch
// from `previous`, up to six Newton steps on G, accepted if they converge inside the
// feasible set on the same branch; else the full search.
TrackingResult track_inscribed_angle(const P3PBearings& bearings, const P3PPoints& points,
                                     const P3PSolution& previous, P3PSolutions& out);
// The same on a precomputed pattern (bit-identical results).
TrackingResult track_inscribed_angle(const P3PBearings& bearings,
                                     const InscribedAnglePattern& pattern,
                                     const P3PSolution& previous, P3PSolutions& out);

// The reference search (P3PSolver::InscribedAngleSampled): on each feasible interval of
// the arc angle theta, `samples` + 1 cosine-clustered samples of F- (ascending) then F+
// (descending), every sign change refined by Illinois to 1e-14 rad.
int solve_inscribed_angle_sampled(const P3PBearings& bearings, const P3PPoints& points,
                                  P3PSolutions& out, int samples = 24);

}  // namespace tandem::pose
