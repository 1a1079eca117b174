// The closed-form root finders under the P3P solvers: accuracy on random polynomials with
// known roots, repeated and nearly repeated roots, degree drops, and the fast cube root.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "tandem/pose/polynomial_roots.hpp"

using namespace tandem::pose;

namespace {

// Coefficients c0..c4 of s * prod (x - r_k) (real roots) times (x^2 - 2 re x + re^2 + im^2)
// for each complex pair.
std::array<double, 5> quartic_from(const std::vector<double>& real,
                                   const std::vector<std::pair<double, double>>& pairs,
                                   double s = 1.0) {
  std::vector<double> p{s};  // highest degree first
  auto mul = [&](const std::vector<double>& f) {
    std::vector<double> q(p.size() + f.size() - 1, 0.0);
    for (size_t i = 0; i < p.size(); ++i) {
      for (size_t j = 0; j < f.size(); ++j)
        q[i + j] += p[i] * f[j];
    }
    p = q;
  };
  for (double r : real)
    mul({1.0, -r});
  for (auto [re, im] : pairs)
    mul({1.0, -2 * re, re * re + im * im});
  std::array<double, 5> c{};
  const size_t deg = p.size() - 1;
  for (size_t k = 0; k <= deg; ++k)
    c[k] = p[deg - k];
  return c;
}

double nearest(const QuarticRoots& r, double x) {
  double best = 1e300;
  for (int k = 0; k < r.count; ++k)
    best = std::min(best, std::fabs(r.x[k] - x));
  return best;
}

}  // namespace

TEST_CASE("cbrt_fast equals std::cbrt to a few ulp over the whole range", "[pose][roots]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> e(-700, 700);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = (i % 2 ? -1 : 1) * std::exp(e(rng));
    worst = std::max(worst, std::fabs(cbrt_fast(x) - std::cbrt(x)) / std::fabs(std::cbrt(x)));
  }
  CHECK(worst < 2e-14);
  CHECK(cbrt_fast(0.0) == 0.0);
  CHECK(cbrt_fast(-27.0) == Approx(-3.0).epsilon(1e-15));
  CHECK(cbrt_fast(1e-310) == Approx(std::cbrt(1e-310)));
  CHECK(std::isinf(cbrt_fast(INFINITY)));
  CHECK(std::isnan(cbrt_fast(NAN)));
}

TEST_CASE("quadratic roots without cancellation", "[pose][roots]") {
  double r[2];
  REQUIRE(solve_monic_quadratic(-1e8, 1.0, r) == 2);
  std::sort(r, r + 2);
  CHECK(r[0] == Approx(1e-8).epsilon(1e-14));
  CHECK(r[1] == Approx(1e8).epsilon(1e-14));
  CHECK(solve_monic_quadratic(0.0, 1.0, r) == 0);
  REQUIRE(solve_monic_quadratic(-2.0, 1.0, r) == 2);  // double root 1
  CHECK(r[0] == 1.0);
  CHECK(r[1] == 1.0);
}

TEST_CASE("largest cubic root, one or three real roots", "[pose][roots]") {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 20000; ++i) {
    double x = 0;
    if (i % 2) {  // three real roots
      double r[3] = {u(rng), u(rng), u(rng)};
      std::sort(r, r + 3);
      const double b = -(r[0] + r[1] + r[2]), c = r[0] * r[1] + r[0] * r[2] + r[1] * r[2],
                   d = -r[0] * r[1] * r[2];
      x = largest_root_monic_cubic(b, c, d);
      // Close roots are ill-conditioned: compare the residual-scaled error.
      CHECK(std::fabs(x - r[2]) < 1e-6 * (1 + std::fabs(r[2])));
    } else {  // one real root r, complex pair re +- i im
      const double r = u(rng), re = u(rng), im = 0.1 + std::fabs(u(rng));
      const double q = re * re + im * im;
      x = largest_root_monic_cubic(-(r + 2 * re), 2 * re * r + q, -r * q);
      CHECK(std::fabs(x - r) < 1e-9 * (1 + std::fabs(r)));
    }
  }
  // Triple root: the closed form loses digits (cube-root conditioning), not the root.
  CHECK(largest_root_monic_cubic(-3, 3, -1) == Approx(1.0).margin(1e-5));
  double roots[3];
  CHECK(solve_monic_cubic(-6, 11, -6, roots) == 3);  // 1, 2, 3
  std::sort(roots, roots + 3);
  CHECK(roots[0] == Approx(1.0));
  CHECK(roots[1] == Approx(2.0));
  CHECK(roots[2] == Approx(3.0));
}

TEST_CASE("quartic: all real roots of random quartics, none invented", "[pose][roots]") {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-5, 5);
  int missed = 0, invented = 0, cases = 0;
  for (int i = 0; i < 30000; ++i, ++cases) {
    std::vector<double> real;
    std::vector<std::pair<double, double>> pairs;
    const int kind = i % 3;  // 4 real, 2 real + pair, 2 pairs
    if (kind == 0) real = {u(rng), u(rng), u(rng), u(rng)};
    if (kind == 1) real = {u(rng), u(rng)}, pairs = {{u(rng), 0.05 + std::fabs(u(rng))}};
    if (kind == 2) pairs = {{u(rng), 0.05 + std::fabs(u(rng))}, {u(rng), 0.05 + std::fabs(u(rng))}};
    const double scale = std::exp(u(rng));
    const QuarticRoots r = solve_quartic(quartic_from(real, pairs, scale));
    std::sort(real.begin(), real.end());
    double min_gap = 1e300;
    for (size_t k = 1; k < real.size(); ++k)
      min_gap = std::min(min_gap, real[k] - real[k - 1]);
    for (double x : real) {
      // A root's error grows like eps / gap for close pairs.
      if (nearest(r, x) > 1e-7 * (1 + std::fabs(x)) / std::min(1.0, min_gap)) ++missed;
    }
    for (int k = 0; k < r.count; ++k) {
      double best = 1e300;
      for (double x : real)
        best = std::min(best, std::fabs(r.x[k] - x));
      if (best > 1e-4) ++invented;
    }
  }
  INFO("cases " << cases);
  CHECK(missed == 0);
  CHECK(invented == 0);
}

TEST_CASE("quartic: a pair of real roots closer than sqrt(eps) is not lost", "[pose][roots]") {
  for (double gap : {1e-4, 1e-7, 1e-9, 1e-12, 0.0}) {
    const QuarticRoots r = solve_quartic(quartic_from({0.7, 0.7 + gap, -1.3, 2.1}, {}));
    INFO("gap " << gap);
    CHECK(nearest(r, 0.7) < 1e-6);
    CHECK(nearest(r, -1.3) < 1e-12);
    CHECK(nearest(r, 2.1) < 1e-12);
  }
}

TEST_CASE("quartic: degree drops to a cubic or a quadratic", "[pose][roots]") {
  // 0 x^4 + (x - 1)(x - 2)(x + 3)
  QuarticRoots r = solve_quartic({6, -7, 0, 1, 0});
  CHECK(r.count == 3);
  CHECK(nearest(r, 1) < 1e-12);
  CHECK(nearest(r, 2) < 1e-12);
  CHECK(nearest(r, -3) < 1e-12);
  r = solve_quartic({-2, 1, 1, 0, 0});  // x^2 + x - 2
  CHECK(r.count == 2);
  CHECK(nearest(r, 1) < 1e-12);
  CHECK(nearest(r, -2) < 1e-12);
  // A tiny leading coefficient sends one root far away; the others stay accurate.
  const auto c = quartic_from({0.5, -0.25, 1.5, -1e9}, {}, 1e-9);
  r = solve_quartic(c);
  CHECK(nearest(r, 0.5) < 1e-9);
  CHECK(nearest(r, -0.25) < 1e-9);
  CHECK(nearest(r, 1.5) < 1e-9);
  // The biquadratic path (q = 0): (x^2 - 1)(x^2 - 4).
  r = solve_quartic({4, 0, -5, 0, 1});
  CHECK(r.count == 4);
  for (double x : {-2.0, -1.0, 1.0, 2.0})
    CHECK(nearest(r, x) < 1e-12);
}
