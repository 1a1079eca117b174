// Real roots of low-degree polynomials for the P3P solvers: closed forms followed by
// Newton polishing. Header-only so that the solvers inline them (a solve costs a few
// hundred nanoseconds; a call boundary per root would show).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace tandem::pose {

// Cube root: a third of the exponent by integer division of the bit pattern (within
// ~4 %), then two Halley steps (cubic convergence: 4e-2 -> 1e-5 -> 1e-15). About three
// times faster than glibc's cbrt; callers polish the result anyway.
inline double cbrt_fast(double x) {
  const double ax = std::fabs(x);
  if (!(ax > 1e-290 && ax < 1e290)) return std::cbrt(x);
  double y = std::bit_cast<double>(std::bit_cast<std::uint64_t>(ax) / 3 + 0x2A9F7893782DA1CEull);
  for (int k = 0; k < 2; ++k) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * ax) / (2.0 * y3 + ax);
  }
  return std::copysign(y, x);
}

// Real roots of x^2 + b x + c = 0 without cancellation. Returns 0 or 2 (a double
// root is returned twice).
inline int solve_monic_quadratic(double b, double c, double roots[2]) {
  const double disc = 0.25 * b * b - c;
  if (!(disc >= 0)) return 0;
  const double big = -0.5 * b - std::copysign(std::sqrt(disc), b);
  roots[0] = big;
  roots[1] = big != 0 ? c / big : 0.0;
  return 2;
}

// One real root of the monic cubic x^3 + b x^2 + c x + d = 0: the largest one, and
// whether it is the only real root (the discriminant is clearly of that sign). Closed
// form (Cardano with one real root, the trigonometric form with three) and one Newton
// step, which recovers the digits the closed form loses near a double root.
struct CubicRoot {
  double x = 0;
  bool only_real = false;  // one real root and a complex pair, by a margin of 1e-10
};
inline CubicRoot largest_root_monic_cubic_info(double b, double c, double d) {
  const double b3 = b * (1.0 / 3.0);
  const double p = c - b * b3;                             // depressed: t^3 + p t + q
  const double q = (2.0 / 27.0) * b * b * b - b3 * c + d;  // x = t - b/3
  const double q2 = 0.25 * q * q, p3 = (p * p * p) * (1.0 / 27.0);
  const double h = q2 + p3;
  CubicRoot out;
  out.only_real = h > 1e-10 * (q2 + std::fabs(p3));
  double t;
  if (h > 0) {
    const double u = cbrt_fast(-0.5 * q - std::copysign(std::sqrt(h), q));
    t = u != 0 ? u - p / (3.0 * u) : 0.0;
  } else {
    const double rho = std::sqrt(std::max(0.0, -p * (1.0 / 3.0)));
    const double z = rho > 0 ? std::clamp(-q / (2.0 * rho * rho * rho), -1.0, 1.0) : 0.0;
    t = 2.0 * rho * std::cos(std::acos(z) * (1.0 / 3.0));
  }
  double x = t - b3;
  const double f = ((x + b) * x + c) * x + d;
  const double df = (3.0 * x + 2.0 * b) * x + c;
  if (df != 0) x -= f / df;
  out.x = x;
  return out;
}
inline double largest_root_monic_cubic(double b, double c, double d) {
  return largest_root_monic_cubic_info(b, c, d).x;
}

// All real roots of the monic cubic x^3 + b x^2 + c x + d = 0 (1 or 3; repeated roots
// repeated). Used only when a quartic degenerates to a cubic.
inline int solve_monic_cubic(double b, double c, double d, double roots[3]) {
  const double x0 = largest_root_monic_cubic(b, c, d);
  // Deflate: x^3 + b x^2 + c x + d = (x - x0)(x^2 + (b + x0) x + (c + (b + x0) x0)).
  const double b1 = b + x0;
  const double c1 = c + b1 * x0;
  roots[0] = x0;
  return 1 + solve_monic_quadratic(b1, c1, roots + 1);
}

struct QuarticRoots {
  int count = 0;
  std::array<double, 4> x{};
  // The root came from a quadratic factor whose discriminant was slightly negative
  // (a double root blurred by rounding); only its real part is known to ~sqrt(eps).
  std::array<bool, 4> near_double{};
};

namespace detail {

// Ferrari on c4 x^4 + ... + c0 with c4 not small against the other coefficients.
inline QuarticRoots ferrari(const std::array<double, 5>& c, double double_tol) {
  QuarticRoots out;
  const double inv = 1.0 / c[4];
  const double a3 = c[3] * inv, a2 = c[2] * inv, a1 = c[1] * inv, a0 = c[0] * inv;
  // Depressed quartic y^4 + p y^2 + q y + r, x = y - a3/4.
  const double s = 0.25 * a3;
  const double s2 = s * s;
  const double p = a2 - 6.0 * s2;
  const double q = a1 - 2.0 * a2 * s + 8.0 * s2 * s;
  const double r = a0 - a1 * s + a2 * s2 - 3.0 * s2 * s2;
  // y^4 + p y^2 + q y + r = (y^2 + p/2 + m)^2 - 2m (y - q/(4m))^2 where m solves the
  // resolvent m^3 + p m^2 + (p^2/4 - r) m - q^2/8 = 0 (it has a root m >= 0).
  const double m = largest_root_monic_cubic(p, 0.25 * p * p - r, -0.125 * q * q);
  auto push_quadratic = [&](double bq, double cq) {
    const double disc = 0.25 * bq * bq - cq;
    if (disc >= 0) {
      double y[2];
      solve_monic_quadratic(bq, cq, y);
      out.x[out.count] = y[0] - s;
      out.near_double[out.count++] = false;
      out.x[out.count] = y[1] - s;
      out.near_double[out.count++] = false;
    } else if (-disc <= double_tol * (0.25 * bq * bq + std::fabs(cq))) {
      out.x[out.count] = -0.5 * bq - s;
      out.near_double[out.count++] = true;
    }
  };
  const double pscale = std::fabs(p) + std::sqrt(std::fabs(r));
  if (m > 1e-14 * pscale && m > 0) {
    const double sq = std::sqrt(2.0 * m);
    const double h = 0.5 * q / sq;
    push_quadratic(-sq, 0.5 * p + m + h);
    push_quadratic(sq, 0.5 * p + m - h);
  } else {
    // q ~ 0: biquadratic z^2 + p z + r with z = y^2.
    double z[2];
    if (solve_monic_quadratic(p, r, z) == 2) {
      for (double zz : z) {
        if (zz >= 0) {
          const double y = std::sqrt(zz);
          out.x[out.count] = y - s;
          out.near_double[out.count++] = false;
          out.x[out.count] = -y - s;
          out.near_double[out.count++] = false;
        }
      }
    }
  }
  return out;
}

}  // namespace detail

// Real roots of c4 x^4 + c3 x^3 + c2 x^2 + c1 x + c0 = 0 (Ferrari with the largest root
// of the resolvent cubic). Every root gets `newton_steps` (default one) Newton steps on the
// undivided polynomial (bench_p3p measures 0-5: docs/pose.md §8.2).
// Quadratic factors whose discriminant is negative by less than `double_tol` of their
// scale yield their real part flagged near_double, so that close real root pairs that
// rounding turned complex are not lost; the caller must verify those.
inline QuarticRoots solve_quartic(const std::array<double, 5>& c, double double_tol = 1e-9,
                                  int newton_steps = 1) {
  QuarticRoots out;
  const double scale =
      std::max({std::fabs(c[0]), std::fabs(c[1]), std::fabs(c[2]), std::fabs(c[3])});
  if (!(std::fabs(c[4]) > 1e-13 * scale)) {
    // Degree drop: a root went to infinity.
    if (!(std::fabs(c[3]) > 1e-13 * scale)) {
      if (std::fabs(c[2]) > 0) {
        double r[2];
        const int n = solve_monic_quadratic(c[1] / c[2], c[0] / c[2], r);
        for (int k = 0; k < n; ++k)
          out.x[out.count++] = r[k];
      }
      return out;
    }
    double r[3];
    const int n = solve_monic_cubic(c[2] / c[3], c[1] / c[3], c[0] / c[3], r);
    for (int k = 0; k < n; ++k)
      out.x[out.count++] = r[k];
    return out;
  }
  if (std::fabs(c[4]) < 1e-5 * scale && std::fabs(c[0]) > std::fabs(c[4])) {
    // A small leading coefficient means a huge root, and the monic form would bury the
    // others in its digits: solve for 1/x instead (the huge root becomes a tiny one).
    const QuarticRoots rev = detail::ferrari({c[4], c[3], c[2], c[1], c[0]}, double_tol);
    for (int k = 0; k < rev.count; ++k) {
      if (rev.x[k] == 0) continue;
      out.x[out.count] = 1.0 / rev.x[k];
      out.near_double[out.count++] = rev.near_double[k];
    }
  } else {
    out = detail::ferrari(c, double_tol);
  }
  for (int k = 0; k < out.count; ++k) {
    if (out.near_double[k]) continue;  // G' ~ 0 there: Newton would be ill-conditioned
    for (int it = 0; it < newton_steps; ++it) {
      const double x = out.x[k];
      const double f = (((c[4] * x + c[3]) * x + c[2]) * x + c[1]) * x + c[0];
      const double df = ((4.0 * c[4] * x + 3.0 * c[3]) * x + 2.0 * c[2]) * x + c[1];
      if (!(df != 0)) break;
      const double step = f / df;
      // A step larger than the root's own scale means the root is ill-conditioned
      // (a near-double pair): keep the closed-form value.
      if (!(std::fabs(step) < 1e-3 * (1.0 + std::fabs(x)))) break;
      out.x[k] = x - step;
    }
  }
  return out;
}

}  // namespace tandem::pose
