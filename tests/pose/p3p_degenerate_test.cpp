// Degenerate and nearly degenerate P3P input: no crash, no garbage. Every solution any
// solver returns must be a proper rotation that reproduces the bearings.
#include <catch2/catch.hpp>
#include <random>

#include "p3p_test_util.hpp"
#include "tandem/geometry/marker_pattern.hpp"

using namespace tandem;
using namespace tandem::pose;

namespace {

const geometry::MarkerPattern kPattern = geometry::MarkerPattern::paper();
const P3PPoints kPoints{kPattern.left, kPattern.middle, kPattern.right};
const P3PSolver kSolvers[] = {P3PSolver::InscribedAngle, P3PSolver::LambdaTwist,
                              P3PSolver::InscribedAngleSampled, P3PSolver::Ding};

// Solves with every solver; checks each output and returns the largest count.
int solve_all_valid(const P3PBearings& b, const P3PPoints& p, double tol = 1e-6) {
  int most = 0;
  for (P3PSolver solver : kSolvers) {
    P3PSolutions out;
    const int n = solve_p3p(solver, b, p, out);
    INFO(to_string(solver));
    CHECK(n >= 0);
    CHECK(n <= 4);
    for (int k = 0; k < n; ++k)
      CHECK(test::valid(out[k], b, p, tol));
    most = std::max(most, n);
  }
  return most;
}

P3PBearings look_from(const Eigen::Vector3d& centre, const P3PPoints& p) {
  P3PBearings b;
  for (int i = 0; i < 3; ++i)
    b[i] = (p[i] - centre).normalized();  // camera axes = pattern axes
  return b;
}

}  // namespace

TEST_CASE("degenerate input gives no solution", "[pose][p3p][degenerate]") {
  const P3PBearings ok = look_from({1.5, 0.1, 0.4}, kPoints);
  for (P3PSolver solver : kSolvers) {
    INFO(to_string(solver));
    P3PSolutions out;
    P3PBearings b = ok;
    b[1] = b[0];  // coincident bearings
    CHECK(solve_p3p(solver, b, kPoints, out) == 0);
    b = ok;
    b[2] = Eigen::Vector3d::Zero();
    CHECK(solve_p3p(solver, b, kPoints, out) == 0);
    b = ok;
    b[0].x() = NAN;
    CHECK(solve_p3p(solver, b, kPoints, out) == 0);
    b = ok;
    b[1].y() = INFINITY;
    CHECK(solve_p3p(solver, b, kPoints, out) == 0);
    P3PPoints line{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0),
                   Eigen::Vector3d(0.2, 0, 0)};
    CHECK(solve_p3p(solver, ok, line, out) == 0);
    P3PPoints same{kPoints[0], kPoints[0], kPoints[2]};
    CHECK(solve_p3p(solver, ok, same, out) == 0);
    P3PPoints nan_points = kPoints;
    nan_points[2].z() = NAN;
    CHECK(solve_p3p(solver, ok, nan_points, out) == 0);
  }
}

TEST_CASE("bearings need not be unit vectors, and the pattern scale is free",
          "[pose][p3p][degenerate]") {
  const Eigen::Vector3d centre(1.7, -0.2, 0.5);
  const P3PBearings unit = look_from(centre, kPoints);
  P3PBearings scaled = unit;
  scaled[0] *= 3.0, scaled[1] *= 0.01, scaled[2] *= 250.0;
  for (P3PSolver solver : kSolvers) {
    P3PSolutions a, b;
    const int na = solve_p3p(solver, unit, kPoints, a);
    const int nb = solve_p3p(solver, scaled, kPoints, b);
    REQUIRE(na == nb);
    for (int k = 0; k < na; ++k)
      CHECK(test::closest(b, nb, a[k].R, a[k].t).position_m < 1e-12);
  }
  for (double scale : {1e-3, 1e3}) {
    P3PPoints p = kPoints;
    for (auto& x : p)
      x *= scale;
    const P3PBearings b = look_from(centre * scale, p);
    for (P3PSolver solver : kSolvers) {
      P3PSolutions out;
      const int n = solve_p3p(solver, b, p, out);
      INFO(to_string(solver) << " scale " << scale);
      const test::Match m = test::closest(out, n, Eigen::Matrix3d::Identity(), -centre * scale);
      CHECK(m.position_m < 1e-9 * scale);
      CHECK(m.rotation < 1e-9);
    }
  }
}

TEST_CASE("nearly degenerate views: edge-on, danger cylinder, tiny angles",
          "[pose][p3p][degenerate]") {
  // Edge-on: the camera in the pattern's plane (the follower at the leader's height);
  // the image points are collinear, the pose is still determined.
  {
    const Eigen::Vector3d centre(1.6, 0.05, 0.0);
    const P3PBearings b = look_from(centre, kPoints);
    for (P3PSolver solver : kSolvers) {
      P3PSolutions out;
      const int n = solve_p3p(solver, b, kPoints, out);
      INFO(to_string(solver));
      CHECK(test::closest(out, n, Eigen::Matrix3d::Identity(), -centre).position_m < 1e-9);
    }
  }
  // On the danger cylinder (through the circumcircle, normal to the pattern plane) the
  // solutions merge; whatever is returned must still be valid.
  {
    const Eigen::Vector3d a = kPoints[0], b = kPoints[1], c = kPoints[2];
    const Eigen::Vector3d ab = b - a, ac = c - a, n = ab.cross(ac);
    const Eigen::Vector3d circ =
        a +
        (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2 * n.squaredNorm());
    const double radius = (a - circ).norm();
    for (double phi = 0.05; phi < 6.28; phi += 0.37) {
      for (double h : {0.05, 0.3, 1.0}) {
        const Eigen::Vector3d centre = circ +
                                       radius * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0) +
                                       Eigen::Vector3d(0, 0, h);
        solve_all_valid(look_from(centre, kPoints), kPoints, 1e-5);
      }
    }
  }
  // Very far: a 22 cm pattern at 500 m subtends 0.03 degrees.
  solve_all_valid(look_from({500, 3, 40}, kPoints), kPoints, 1e-5);
  // Nearly coincident bearings.
  P3PBearings b = look_from({1.5, 0, 0.3}, kPoints);
  b[1] = (b[0] + 1e-9 * Eigen::Vector3d(0, 1, 0)).normalized();
  solve_all_valid(b, kPoints, 1e-5);
}

TEST_CASE("random garbage bearings: valid solutions or none", "[pose][p3p][degenerate]") {
  std::mt19937_64 rng(404);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int c = 0; c < 20000; ++c) {
    P3PBearings b;
    for (auto& x : b)
      x = Eigen::Vector3d(u(rng), u(rng), u(rng));  // also behind the camera
    solve_all_valid(b, kPoints, 1e-5);
  }
}
