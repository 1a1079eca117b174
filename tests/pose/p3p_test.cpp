// P3P solvers (inscribed-angle; the in-tree Lambda Twist and Ding re-implementations) on
// noise-free problems: the truth among the solutions, to 1e-9 m, in the follower's operating range
// (10^6 poses) and on generic problems; the unique choice by the operating-range constraints; the
// sampled reference, symmetric views, roots at the feasibility edge, and the tracking entry point.
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>
#include <vector>

#include "p3p_test_util.hpp"
#include "tandem/pose/inscribed_angle_p3p.hpp"
#include "tandem/pose/plausibility.hpp"
#include "tandem/pose/synthetic_scenes.hpp"

using namespace tandem;
using namespace tandem::pose;
using test::closest;

namespace {

const camera::CameraModel kCamera = camera::CameraModel::reference();
const geometry::MarkerPattern kPattern = geometry::MarkerPattern::paper();
const geometry::CameraMount kMount = geometry::CameraMount::paper_vertical();
const P3PPoints kPoints{kPattern.left, kPattern.middle, kPattern.right};

P3PBearings bearings_of(const synthetic::Scene& s) {
  return {s.bearings[0], s.bearings[1], s.bearings[2]};
}

struct Tally {
  long cases = 0, exact = 0, found = 0, solutions = 0, invalid = 0;
  double worst_exact_m = 0;
  // The choice by constraints, with gravity (0) and with the follower's body up (1).
  long unique_right[2] = {0, 0}, unique_wrong[2] = {0, 0}, ambiguous[2] = {0, 0}, none[2] = {0, 0};
};

void tally(Tally& t, const P3PSolutions& sols, int n, const synthetic::Scene& s,
           const P3PBearings& b) {
  ++t.cases;
  t.solutions += n;
  const Eigen::Matrix3d& R = s.camera_from_pattern.linear();
  const Eigen::Vector3d& tt = s.camera_from_pattern.translation();
  const test::Match m = closest(sols, n, R, tt);
  for (int k = 0; k < n; ++k)
    t.invalid += !test::valid(sols[k], b, kPoints);
  if (m.position_m <= 1e-6 && m.rotation <= 1e-6) ++t.found;
  if (m.position_m <= 1e-9 && m.rotation <= 1e-9) {
    ++t.exact;
    t.worst_exact_m = std::max(t.worst_exact_m, m.position_m);
  }
  const Eigen::Vector3d ups[2] = {
      -s.gravity_cam, kMount.body_from_camera.linear().transpose() * -Eigen::Vector3d::UnitZ()};
  for (int mode = 0; mode < 2; ++mode) {
    int plausible = 0, pick = -1;
    for (int k = 0; k < n; ++k) {
      if (assess_plausibility(sols[k], ups[mode], mode == 0, PlausibilityConfig{}).ok()) {
        ++plausible, pick = k;
      }
    }
    if (plausible == 0) ++t.none[mode];
    if (plausible > 1) ++t.ambiguous[mode];
    if (plausible == 1) {
      if (pick == m.index && m.position_m <= 1e-6) {
        ++t.unique_right[mode];
      } else {
        ++t.unique_wrong[mode];
      }
    }
  }
}

void report(const char* name, const Tally& t) {
  std::printf(
      "%-24s cases %ld  truth found %.6f (exact to 1e-9: %.6f, worst %.2g m)  solutions/case "
      "%.3f  invalid %ld\n"
      "%-24s   with gravity: unique right %.6f wrong %.6f ambiguous %.6f none %.6f\n"
      "%-24s   body up:      unique right %.6f wrong %.6f ambiguous %.6f none %.6f\n",
      name, t.cases, double(t.found) / t.cases, double(t.exact) / t.cases, t.worst_exact_m,
      double(t.solutions) / t.cases, t.invalid, "", double(t.unique_right[0]) / t.cases,
      double(t.unique_wrong[0]) / t.cases, double(t.ambiguous[0]) / t.cases,
      double(t.none[0]) / t.cases, "", double(t.unique_right[1]) / t.cases,
      double(t.unique_wrong[1]) / t.cases, double(t.ambiguous[1]) / t.cases,
      double(t.none[1]) / t.cases);
}

}  // namespace

TEST_CASE("P3P on 10^6 noise-free operating-range poses: truth found, exact, unique",
          "[pose][p3p]") {
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, synthetic::OperatingRange{}, 20240501);
  const P3PSolver solvers[] = {P3PSolver::InscribedAngle, P3PSolver::LambdaTwist, P3PSolver::Ding};
  Tally tallies[3];
  for (int c = 0; c < 1000000; ++c) {
    const synthetic::Scene s = gen.next();
    const P3PBearings b = bearings_of(s);
    for (int k = 0; k < 3; ++k) {
      P3PSolutions sols;
      const int n = solve_p3p(solvers[k], b, kPoints, sols);
      tally(tallies[k], sols, n, s, b);
    }
  }
  for (int k = 0; k < 3; ++k) {
    const Tally& t = tallies[k];
    report(std::string(to_string(solvers[k])).c_str(), t);
    INFO(to_string(solvers[k]));
    CHECK(double(t.exact) / t.cases >= 0.9999);  // truth to 1e-9 m and 1e-9 in R
    CHECK(t.invalid == 0);
    for (int mode = 0; mode < 2; ++mode) {
      INFO("mode " << (mode == 0 ? "gravity" : "body up"));
      CHECK(double(t.unique_wrong[mode]) / t.cases < 0.001);
      CHECK(double(t.unique_right[mode]) / t.cases > 0.99);
    }
  }
}

TEST_CASE("P3P on generic problems: wide field of view, depths 0.1 to 100", "[pose][p3p]") {
  // The usual solver benchmark: image points uniform in [-1, 1]^2 normalised
  // coordinates, random rotation and depths, random triangles.
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1, 1), depth(0.1, 100);
  long cases = 0, found[4] = {0, 0, 0, 0}, same_count = 0, same_ding = 0, invalid = 0;
  for (int c = 0; c < 100000; ++c, ++cases) {
    Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
    q.normalize();
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    P3PBearings b;
    P3PPoints p;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d x = Eigen::Vector3d(u(rng), u(rng), 1.0) * depth(rng);
      b[i] = x.normalized();
      p[i] = R.transpose() * (x - t);
    }
    int counts[4];
    const P3PSolver solvers[] = {P3PSolver::InscribedAngle, P3PSolver::LambdaTwist,
                                 P3PSolver::InscribedAngleSampled, P3PSolver::Ding};
    for (int k = 0; k < 4; ++k) {
      if (k == 2 && c % 10) continue;  // the sampled search is slow: every tenth case
      P3PSolutions sols;
      counts[k] = solve_p3p(solvers[k], b, p, sols);
      const test::Match m = closest(sols, counts[k], R, t);
      // Relative to the scene's scale (depths up to 100).
      const double scale = 1.0 + t.norm();
      if (m.position_m <= 1e-6 * scale && m.rotation <= 1e-6) ++found[k];
      for (int j = 0; j < counts[k]; ++j)
        invalid += !test::valid(sols[j], b, p, 1e-5);
    }
    same_count += counts[0] == counts[1];
    same_ding += counts[0] == counts[3];
  }
  std::printf(
      "generic problems: truth found IA %.6f LT %.6f sampled %.6f Ding %.6f; same count IA/LT "
      "%.6f IA/Ding %.6f\n",
      double(found[0]) / cases, double(found[1]) / cases, double(found[2]) / (cases / 10),
      double(found[3]) / cases, double(same_count) / cases, double(same_ding) / cases);
  CHECK(double(found[0]) / cases >= 0.9999);
  CHECK(double(found[1]) / cases >= 0.9999);
  CHECK(double(found[3]) / cases >= 0.9999);
  CHECK(double(same_count) / cases >= 0.999);
  CHECK(double(same_ding) / cases >= 0.999);
  // The sampled search misses near-double roots (vision.md 1.5); it is a cross-check.
  CHECK(double(found[2]) / (cases / 10) >= 0.95);
  CHECK(invalid == 0);
}

TEST_CASE("the sampled reference search finds the same solutions", "[pose][p3p]") {
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, synthetic::OperatingRange{}, 99);
  int agree = 0, cases = 0;
  for (int c = 0; c < 5000; ++c, ++cases) {
    const synthetic::Scene s = gen.next();
    const P3PBearings b = bearings_of(s);
    P3PSolutions fast, sampled;
    const int nf = solve_p3p(P3PSolver::InscribedAngle, b, kPoints, fast);
    const int ns = solve_p3p(P3PSolver::InscribedAngleSampled, b, kPoints, sampled);
    bool same = nf == ns;
    for (int k = 0; k < ns && same; ++k) {
      same = closest(fast, nf, sampled[k].R, sampled[k].t).position_m < 1e-9;
    }
    agree += same;
  }
  CHECK(agree == cases);
}

TEST_CASE("symmetric views: the follower straight behind the leader", "[pose][p3p]") {
  // On the pattern's plane of symmetry both P3P solutions have d_left = d_right: with the
  // base of the isosceles triangle as chord they would share one root (a double root of
  // G). The chosen chord avoids that, and all solvers find both solutions exactly.
  const InscribedAngleChord ch = choose_inscribed_angle_chord(kPoints);
  CHECK(ch.n != 1);  // the middle ball (the isosceles apex) is not the apex of the chord
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int c = 0; c < 2000; ++c) {
    const double d = 0.3 + 4.7 * u(rng), elev = (-30 + 60 * u(rng)) * M_PI / 180;
    const Eigen::Vector3d centre(d * std::cos(elev), 0, d * std::sin(elev));
    const Eigen::Vector3d z = (Eigen::Vector3d(0, 0, 0.02 * (u(rng) - 0.5)) - centre).normalized();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
    Eigen::Matrix3d pattern_from_camera;
    pattern_from_camera << x, z.cross(x), z;
    const Eigen::Matrix3d R = pattern_from_camera.transpose();
    const Eigen::Vector3d t = -R * centre;
    P3PBearings b;
    for (int i = 0; i < 3; ++i)
      b[i] = (R * kPoints[i] + t).normalized();
    for (P3PSolver solver : {P3PSolver::InscribedAngle, P3PSolver::LambdaTwist,
                             P3PSolver::InscribedAngleSampled, P3PSolver::Ding}) {
      P3PSolutions sols;
      const int n = solve_p3p(solver, b, kPoints, sols);
      INFO(to_string(solver) << " d " << d << " elevation " << elev);
      CHECK(n == 2);
      const test::Match m = closest(sols, n, R, t);
      CHECK(m.position_m < 1e-9);
      CHECK(m.rotation < 1e-9);
    }
  }
}

TEST_CASE("roots next to the feasibility edge are found", "[pose][p3p]") {
  // Far away the true root sits close to the end of a feasible interval, where the two
  // branches meet (vision.md 1.5: a plain sign-change scan missed 5-18 % there).
  synthetic::OperatingRange far;
  far.min_distance_m = 3.0;
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, far, 2024);
  int near_edge = 0, outside = 0;
  int found[4] = {0, 0, 0, 0};
  for (int c = 0; c < 200000; ++c) {
    const synthetic::Scene s = gen.next();
    const P3PBearings b = bearings_of(s);
    const FeasibleSet fs = inscribed_angle_feasible_set(b, kPoints);
    const double k = s.centres_cam[fs.chord.j].norm() / s.centres_cam[fs.chord.i].norm();
    double edge = 1e300;
    bool inside = false;
    for (int iv = 0; iv < fs.count; ++iv) {
      inside = inside || (k >= fs.lo[iv] * (1 - 1e-12) && k <= fs.hi[iv] * (1 + 1e-12));
      if (fs.lo[iv] > 0) edge = std::min(edge, std::fabs(k - fs.lo[iv]));
      if (std::isfinite(fs.hi[iv])) edge = std::min(edge, std::fabs(k - fs.hi[iv]));
    }
    outside += !inside;
    if (edge > 1e-4 * k) continue;
    ++near_edge;
    const P3PSolver solvers[] = {P3PSolver::InscribedAngle, P3PSolver::LambdaTwist,
                                 P3PSolver::InscribedAngleSampled, P3PSolver::Ding};
    for (int j = 0; j < 4; ++j) {
      P3PSolutions sols;
      const int n = solve_p3p(solvers[j], b, kPoints, sols);
      const test::Match m =
          closest(sols, n, s.camera_from_pattern.linear(), s.camera_from_pattern.translation());
      found[j] += m.position_m < 1e-9 && m.rotation < 1e-9;
    }
  }
  std::printf(
      "feasibility edge: %d of 200000 roots within 1e-4 of an interval end; found IA %d LT %d "
      "sampled %d Ding %d\n",
      near_edge, found[0], found[1], found[2], found[3]);
  CHECK(outside == 0);  // the closed-form feasible set holds every true root
  REQUIRE(near_edge >= 20);
  CHECK(found[0] == near_edge);
  CHECK(found[1] == near_edge);
  CHECK(found[2] == near_edge);
  CHECK(found[3] == near_edge);
}

TEST_CASE("tracking: Newton from the previous frame's root", "[pose][p3p][tracking]") {
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, synthetic::OperatingRange{}, 31);
  std::mt19937_64 rng(32);
  std::normal_distribution<double> jitter(0, 1);
  int tracked = 0, exact = 0, fell_back_found = 0, cases = 0;
  for (int c = 0; c < 20000; ++c, ++cases) {
    const synthetic::Scene s = gen.next();
    // The previous frame: 1/60 s earlier, moved by ~1 cm and turned by ~0.5 degree.
    P3PSolution prev;
    prev.R = s.camera_from_pattern.linear() *
             Eigen::AngleAxisd(0.01 * jitter(rng),
                               Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)).normalized())
                 .toRotationMatrix();
    prev.t = s.camera_from_pattern.translation() +
             0.01 * Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
    P3PSolutions out;
    const TrackingResult r = solve_p3p_tracking(bearings_of(s), kPoints, prev, out);
    const test::Match m =
        closest(out, r.count, s.camera_from_pattern.linear(), s.camera_from_pattern.translation());
    tracked += r.tracked;
    if (r.tracked) {
      CHECK(r.count == 1);
      exact += m.position_m < 1e-9 && m.rotation < 1e-9;
    } else {
      fell_back_found += m.position_m < 1e-9;
    }
  }
  std::printf("tracking: %d of %d tracked, %d exact; fallbacks found the truth %d times\n", tracked,
              cases, exact, fell_back_found);
  CHECK(tracked >= 0.99 * cases);
  CHECK(exact == tracked);
  CHECK(fell_back_found == cases - tracked);

  // A useless previous pose falls back to the full search, which still has the truth.
  const synthetic::Scene s = gen.next();
  P3PSolution junk;
  junk.t = Eigen::Vector3d(NAN, 0, 1);
  P3PSolutions out;
  const TrackingResult r = solve_p3p_tracking(bearings_of(s), kPoints, junk, out);
  CHECK_FALSE(r.tracked);
  const test::Match m =
      closest(out, r.count, s.camera_from_pattern.linear(), s.camera_from_pattern.translation());
  CHECK(m.position_m < 1e-9);
  // Seeded with the other solution, tracking stays on that solution's branch.
  P3PSolutions all;
  const int n = solve_p3p(P3PSolver::InscribedAngle, bearings_of(s), kPoints, all);
  REQUIRE(n == 2);
  const int other =
      1 -
      closest(all, n, s.camera_from_pattern.linear(), s.camera_from_pattern.translation()).index;
  const TrackingResult r2 = solve_p3p_tracking(bearings_of(s), kPoints, all[other], out);
  CHECK(r2.tracked);
  CHECK((out[0].t - all[other].t).norm() < 1e-9);
}

TEST_CASE(
    "inscribed-angle on a precomputed pattern (solve, default refinement, tracking): the same "
    "solutions bit for bit",
    "[pose][p3p]") {
  // The operating range on the paper's pattern, and generic problems whose points change.
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, synthetic::OperatingRange{}, 77);
  const InscribedAnglePattern paper = inscribed_angle_pattern(kPoints);
  REQUIRE(paper.valid);
  std::mt19937_64 rng(78);
  std::uniform_real_distribution<double> u(-1, 1);
  long solutions = 0;
  for (int c = 0; c < 100000; ++c) {
    P3PBearings b = bearings_of(gen.next());
    P3PPoints points = kPoints;
    if (c % 2) {  // a random triangle seen from random directions
      for (int k = 0; k < 3; ++k) {
        points[k] = Eigen::Vector3d(u(rng), u(rng), u(rng));
        b[k] = Eigen::Vector3d(u(rng), u(rng), 1.0);
      }
    }
    const InscribedAnglePattern pattern = c % 2 ? inscribed_angle_pattern(points) : paper;
    P3PSolutions a, p, d;
    const int na = solve_inscribed_angle(b, points, a);
    const int np = solve_inscribed_angle(b, pattern, p);
    const int nd = solve_inscribed_angle(b, pattern, IaRefinement{}, d);  // the defaults
    REQUIRE(na == np);
    REQUIRE(na == nd);
    for (int k = 0; k < na; ++k) {
      REQUIRE(a[k].R == p[k].R);
      REQUIRE(a[k].t == p[k].t);
      REQUIRE(a[k].R == d[k].R);
      REQUIRE(a[k].t == d[k].t);
    }
    if (na > 0) {  // tracking from the first solution, on the points and on the pattern
      P3PSolutions ta, tp;
      const TrackingResult ra = track_inscribed_angle(b, points, a[0], ta);
      const TrackingResult rp = track_inscribed_angle(b, pattern, a[0], tp);
      REQUIRE(ra.count == rp.count);
      REQUIRE(ra.tracked == rp.tracked);
      for (int k = 0; k < ra.count; ++k) {
        REQUIRE(ta[k].R == tp[k].R);
        REQUIRE(ta[k].t == tp[k].t);
      }
    }
    solutions += na;
  }
  CHECK(solutions > 100000);
  const P3PPoints collinear{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                            Eigen::Vector3d(2, 0, 0)};
  CHECK_FALSE(inscribed_angle_pattern(collinear).valid);
  P3PSolutions none;
  CHECK(solve_inscribed_angle(bearings_of(gen.next()), inscribed_angle_pattern(collinear), none) ==
        0);
}
