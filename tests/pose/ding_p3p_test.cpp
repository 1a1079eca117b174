// The in-tree re-implementation of Ding et al.'s adjoint P3P solver, step by step: the
// cubic's root makes the pencil member degenerate, the adjugate splits it into the two
// lines, the true depths lie on one of them, and with one real root of the cubic the
// other line meets the conics in no real point (why the solver may skip it).
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>
#include <vector>

#include "p3p_test_util.hpp"
#include "tandem/pose/ding_p3p.hpp"
#include "tandem/pose/synthetic_scenes.hpp"
#include "tandem/test/bench.hpp"

using namespace tandem;
using namespace tandem::pose;
using tandem::test::quantile;

namespace {

const geometry::MarkerPattern kPattern = geometry::MarkerPattern::paper();
const P3PPoints kPoints{kPattern.left, kPattern.middle, kPattern.right};

struct Problem {
  P3PBearings b;
  P3PPoints p;
  Eigen::Vector3d depths;
};

// Generic problems (as p3p_test.cpp's): image points in [-1, 1]^2, depths 0.1-100.
Problem generic(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1), depth(0.1, 100);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d t(u(rng), u(rng), u(rng));
  Problem pr;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d x = Eigen::Vector3d(u(rng), u(rng), 1.0) * depth(rng);
    pr.b[i] = x.normalized();
    pr.p[i] = R.transpose() * (x - t);
    pr.depths[i] = x.norm();
  }
  return pr;
}

// Real points where the line u . l = 0 meets the conic D (homogeneous, up to scale).
int real_points(const Eigen::Vector3d& u, const Eigen::Matrix3d& D) {
  // Two independent directions in the plane u . l = 0.
  Eigen::Vector3d e = Eigen::Vector3d::Unit(0);
  if (std::fabs(u.normalized().x()) > 0.6) e = Eigen::Vector3d::Unit(1);
  const Eigen::Vector3d v0 = u.cross(e).normalized(), v1 = u.cross(v0).normalized();
  const double q2 = v1.dot(D * v1), q1 = v0.dot(D * v1), q0 = v0.dot(D * v0);
  return q1 * q1 - q2 * q0 >= -1e-12 * (q1 * q1 + std::fabs(q2 * q0)) ? 2 : 0;
}

}  // namespace

TEST_CASE("Ding re-implementation: degenerate pencil member, its lines, the skipped line",
          "[pose][p3p][ding]") {
  std::mt19937_64 rng(2023);
  long cases = 0, valid = 0, on_line = 0, one_real = 0, second_complex = 0, first_real = 0;
  std::vector<double> det, split;
  for (int c = 0; c < 100000; ++c) {
    const Problem pr = generic(rng);
    const DingPencil pen = ding_pencil(pr.b, pr.p);
    ++cases;
    if (!pen.valid) continue;
    ++valid;
    // det(C) = 0 relative to the product of C's column norms (Hadamard's bound).
    const double scale = pen.C.col(0).norm() * pen.C.col(1).norm() * pen.C.col(2).norm();
    det.push_back(std::fabs(pen.C.determinant()) / scale);
    // C = s (l m^T + m l^T) for some scale s.
    const Eigen::Matrix3d lm =
        pen.lines[0] * pen.lines[1].transpose() + pen.lines[1] * pen.lines[0].transpose();
    const double s = (lm.array() * pen.C.array()).sum() / lm.squaredNorm();
    split.push_back((s * lm - pen.C).norm() / pen.C.norm());
    // The true depths lie on one of the lines.
    const Eigen::Vector3d d = pr.depths.normalized();
    const double off = std::min(std::fabs(pen.lines[0].normalized().dot(d)),
                                std::fabs(pen.lines[1].normalized().dot(d)));
    on_line += off < 1e-7;
    if (pen.only_real_root) {
      ++one_real;
      const int r0 = real_points(pen.lines[0], pen.D1), r1 = real_points(pen.lines[1], pen.D1);
      first_real += r0 > 0;
      second_complex += (r0 > 0) != (r1 > 0);  // exactly one line carries real points
    }
  }
  std::printf(
      "ding pencil: %ld of %ld valid, truth on a line %ld; relative det(C) p99 %.1e max %.1e, "
      "split p99 %.1e max %.1e; one real root %ld, exactly one line real %ld (first %ld)\n",
      valid, cases, on_line, quantile(det, 0.99), quantile(det, 1), quantile(split, 0.99),
      quantile(split, 1), one_real, second_complex, first_real);
  CHECK(valid >= 0.9999 * cases);
  CHECK(on_line >= 0.9999 * cases);
  CHECK(quantile(det, 0.99) < 1e-12);
  CHECK(quantile(det, 1) < 1e-5);  // ill-conditioned tail; Gauss-Newton polishes the depths
  CHECK(quantile(split, 0.99) < 1e-12);
  CHECK(quantile(split, 1) < 1e-5);
  REQUIRE(one_real > 0.1 * cases);
  CHECK(second_complex >= one_real - one_real / 10000);
}

TEST_CASE("Ding re-implementation: the truth on operating-range and generic problems",
          "[pose][p3p][ding]") {
  // Against the in-tree Lambda Twist on the same problems: the same solution counts.
  std::mt19937_64 rng(404);
  long found = 0, same = 0, invalid = 0, cases = 0;
  for (int c = 0; c < 100000; ++c, ++cases) {
    const Problem pr = generic(rng);
    P3PSolutions d, lt;
    const int nd = solve_p3p(P3PSolver::Ding, pr.b, pr.p, d);
    const int nl = solve_p3p(P3PSolver::LambdaTwist, pr.b, pr.p, lt);
    same += nd == nl;
    bool hit = false;
    for (int k = 0; k < nd; ++k) {
      invalid += !pose::test::valid(d[k], pr.b, pr.p, 1e-5);
      Eigen::Vector3d depth;
      for (int i = 0; i < 3; ++i)
        depth[i] = (d[k].R * pr.p[i] + d[k].t).norm();
      hit = hit || (depth - pr.depths).norm() <= 1e-6 * pr.depths.norm();
    }
    found += hit;
  }
  std::printf("ding generic: truth found %.6f, same count as lambda-twist %.6f, invalid %ld\n",
              double(found) / cases, double(same) / cases, invalid);
  CHECK(double(found) / cases >= 0.9999);
  CHECK(double(same) / cases >= 0.999);
  CHECK(invalid == 0);
}
