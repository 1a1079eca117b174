#include "tandem/pose/inscribed_angle_p3p.hpp"

#include <cmath>
#include <limits>

#include "p3p_common.hpp"
#include "tandem/pose/polynomial_roots.hpp"

namespace tandem::pose {

namespace {

// Everything the inscribed-angle formulation needs, computed from cross products so that
// small apex angles (a 22 cm pattern at 5 m subtends 2.5 degrees) keep their relative
// precision: 1 - cos would lose half of the digits.
//
// Names follow docs/pose.md: chord i-j with apex angle gamma, third point n with
// alpha = angle(i, n) and beta = angle(n, j); a = |Pi Pn|, b = |Pn Pj|, c = |Pi Pj|.
// The unknown is x = k - cos gamma, k = d_j / d_i. In x:
//   Q(x) = x^2 + sin^2 gamma             (= c^2 / d_i^2, law of cosines on i-j)
//   E(x) = abar x^2 + E0                 (branch radicand, abar = a^2/c^2)
//   A(x) = A2 x^2 + A1 x + A0,  B(x) = B1 x + B0
//   F+-  = A +- sqrt(E) B                (residual of triangle n-j on either branch)
//   G    = F+ F- = A^2 - E B^2           (quartic; >= 0 where E < 0)
struct IaProblem {
  InscribedAngleChord ch;
  P3PBearings f;
  const InscribedAnglePattern* pattern = nullptr;  // the constants of the points
  detail::DistanceSystem sys;
  double c = 0;             // |Pi Pj|
  double cg = 0;            // cos gamma
  double sg2 = 0, sa2 = 0;  // sin^2 gamma, sin^2 alpha
  double abar = 0, E0 = 0;  // E(x) = abar x^2 + E0
  double A2 = 0, A1 = 0, A0 = 0;
  double B1 = 0, B0 = 0;
  detail::DepthSet depths;  // solutions emitted so far
  IaRefinement refine;

  // The bearings' part; `pat` (the points' part) must outlive this problem.
  bool init(const P3PBearings& bearings, const InscribedAnglePattern& pat) {
    if (!pat.valid) return false;
    pattern = &pat;
    ch = pat.chord;
    if (!detail::normalise(bearings, f)) return false;
    const Eigen::Vector3d& l = f[ch.i];
    const Eigen::Vector3d& m = f[ch.n];
    const Eigen::Vector3d& r = f[ch.j];
    const Eigen::Vector3d u = l.cross(m), v = m.cross(r), w = l.cross(r);
    sa2 = u.squaredNorm();
    const double sb2 = v.squaredNorm();
    sg2 = w.squaredNorm();
    // Coincident bearings: no triangle to see.
    if (!(sa2 > 1e-24 && sb2 > 1e-24 && sg2 > 1e-24)) return false;
    const double ca = l.dot(m), cb = m.dot(r);
    cg = l.dot(r);
    const double vol = l.dot(v);  // det[l m r]
    c = pat.c;
    abar = pat.abar;
    const double rho = pat.rho;
    E0 = abar * sg2 - sa2;
    A2 = 1.0 + rho;
    A1 = -2.0 * u.dot(v);  // 2 (cos gamma - cos alpha cos beta), Lagrange identity
    A0 = sb2 - sa2 - vol * vol + rho * sg2;
    B1 = -2.0 * cb;
    B0 = 2.0 * v.dot(w);  // 2 (cos alpha - cos beta cos gamma)
    sys = {cg, ca, cb, pat.c2, pat.a2, pat.b2, pat.w_ij, pat.w_in, pat.w_jn};
    return std::isfinite(A0 + A1 + B0 + E0);
  }

  std::array<double, 5> quartic() const {
    const double B00 = B0 * B0, B01 = B0 * B1, B11 = B1 * B1;
    return {A0 * A0 - E0 * B00,                               //
            2.0 * A1 * A0 - 2.0 * E0 * B01,                   //
            A1 * A1 + 2.0 * A2 * A0 - abar * B00 - E0 * B11,  //
            2.0 * A2 * A1 - 2.0 * abar * B01,                 //
            A2 * A2 - abar * B11};
  }

  double ca() const { return sys.cin; }

  // Depths and pose for depth ratios (k, mu = d_n / d_i) on the circle; returns the new
  // count. `polish` forces the Newton polish (near-double roots).
  int emit(double x, double mu, bool polish, P3PSolutions& out, int count) {
    const double k = x + cg;
    if (!(k > 0) || !(mu > 0)) return count;
    double di = c / std::sqrt(x * x + sg2);
    double dj = k * di, dn = mu * di;
    double res = sys.residual(di, dj, dn);
    if (polish || res > refine.polish_above) res = sys.polish(di, dj, dn, refine.polish_steps);
    if (!(res < 1e-9) || !(di > 0 && dj > 0 && dn > 0)) return count;
    if (!depths.insert(di, dj, dn)) return count;
    out[count] = detail::pose_from_basis(pattern->basis, pattern->pi, di * f[ch.i], dj * f[ch.j],
                                         dn * f[ch.n]);
    return count + 1;
  }

  // One root x of G to its P3P solution(s): the branch follows from F = 0, i.e.
  // s sqrt(E) = -A/B, so mu = cos alpha - A/B with no square root. Where B ~ 0 the two
  // branches meet (both may be solutions): try both and let the polish decide.
  int emit_root(double x, bool near_double, P3PSolutions& out, int count) {
    // Outside the closed-form feasible set (E < 0) G = A^2 + |E| B^2 vanishes only where
    // A = B = 0, which is no P3P solution.
    const double E = abar * x * x + E0;
    if (E < -1e-9 * (abar * x * x + std::fabs(E0))) return count;
    const double B = B1 * x + B0;
    const double bscale = std::fabs(B0) + std::fabs(B1 * x);
    if (!near_double && std::fabs(B) > 1e-6 * bscale) {
      const double A = (A2 * x + A1) * x + A0;
      return emit(x, ca() - A / B, false, out, count);
    }
    const double root_e = std::sqrt(std::max(0.0, E));
    count = emit(x, ca() + root_e, true, out, count);
    return emit(x, ca() - root_e, true, out, count);
  }
};

// The residual on one branch in the arc angle theta (the reference formulation).
struct ThetaResidual {
  double D, gamma, ca, cb, sa2, a2, b2;
  int s;
  double depth_i(double th) const { return D * std::sin(th); }
  double depth_j(double th) const { return D * std::sin(th - gamma); }
  double depth_n(double th) const {
    const double di = depth_i(th);
    return di * ca + s * std::sqrt(std::max(0.0, a2 - di * di * sa2));
  }
  double operator()(double th) const {
    const double dn = depth_n(th), dj = depth_j(th);
    return dn * dn + dj * dj - 2 * dn * dj * cb - b2;
  }
};

// Illinois (modified regula falsi) on a bracket [x0, x1] with f0 f1 <= 0.
template <class F>
double illinois(const F& f, double x0, double x1, double f0, double f1) {
  if (f0 == 0) return x0;
  if (f1 == 0) return x1;
  int side = 0;
  for (int it = 0; it < 100 && std::fabs(x1 - x0) > 1e-14; ++it) {
    const double x = (x0 * f1 - x1 * f0) / (f1 - f0);
    const double fx = f(x);
    if (fx == 0) return x;
    if ((fx > 0) == (f1 > 0)) {
      x1 = x, f1 = fx;
      if (side == -1) f0 *= 0.5;
      side = -1;
    } else {
      x0 = x, f0 = fx;
      if (side == 1) f1 *= 0.5;
      side = 1;
    }
  }
  return std::fabs(f0) < std::fabs(f1) ? x0 : x1;
}

}  // namespace

InscribedAngleChord choose_inscribed_angle_chord(const P3PPoints& p) {
  const double s01 = (p[0] - p[1]).squaredNorm();
  const double s02 = (p[0] - p[2]).squaredNorm();
  const double s12 = (p[1] - p[2]).squaredNorm();
  // Apex candidate n, its two sides' mismatch.
  const double m0 = std::fabs(s01 - s02), m1 = std::fabs(s01 - s12), m2 = std::fabs(s02 - s12);
  if (m0 >= m1 && m0 >= m2) return {1, 2, 0};
  if (m1 >= m2) return {0, 2, 1};
  return {0, 1, 2};
}

InscribedAnglePattern inscribed_angle_pattern(const P3PPoints& points) {
  InscribedAnglePattern p;
  p.chord = choose_inscribed_angle_chord(points);
  const Eigen::Vector3d& pi = points[p.chord.i];
  const Eigen::Vector3d& pj = points[p.chord.j];
  const Eigen::Vector3d& pn = points[p.chord.n];
  detail::PatternBasis basis;
  if (!basis.init(pi, pj, pn)) return p;
  p.pi = basis.pi;
  p.pj = pj;
  p.pn = pn;
  p.basis = basis.inverse;
  p.c2 = (pi - pj).squaredNorm();
  p.a2 = (pi - pn).squaredNorm();
  p.b2 = (pn - pj).squaredNorm();
  p.c = std::sqrt(p.c2);
  p.abar = p.a2 / p.c2;
  p.rho = (p.a2 - p.b2) / p.c2;
  const detail::DistanceSystem weights(0, 0, 0, p.c2, p.a2, p.b2);
  p.w_ij = weights.wij, p.w_in = weights.win, p.w_jn = weights.wjn;
  p.valid = true;
  return p;
}

FeasibleSet inscribed_angle_feasible_set(const P3PBearings& bearings, const P3PPoints& points) {
  FeasibleSet fs;
  const InscribedAnglePattern pattern = inscribed_angle_pattern(points);
  fs.chord = pattern.chord;
  IaProblem pr;
  if (!pr.init(bearings, pattern)) return fs;
  // E(x) >= 0  <=>  x^2 >= h = -E0/abar, with k = x + cos gamma > 0.
  const double inf = std::numeric_limits<double>::infinity();
  const double h = -pr.E0 / pr.abar;
  if (h <= 0) {
    fs.lo[0] = 0, fs.hi[0] = inf, fs.count = 1;
    return fs;
  }
  const double w = std::sqrt(h);
  if (pr.cg - w > 0) fs.lo[fs.count] = 0, fs.hi[fs.count++] = pr.cg - w;
  fs.lo[fs.count] = std::max(0.0, pr.cg + w), fs.hi[fs.count++] = inf;
  return fs;
}

int solve_inscribed_angle(const P3PBearings& bearings, const P3PPoints& points, P3PSolutions& out) {
  return solve_inscribed_angle(bearings, inscribed_angle_pattern(points), out);
}

int solve_inscribed_angle(const P3PBearings& bearings, const InscribedAnglePattern& pattern,
                          P3PSolutions& out) {
  return solve_inscribed_angle(bearings, pattern, IaRefinement{}, out);
}

int solve_inscribed_angle(const P3PBearings& bearings, const InscribedAnglePattern& pattern,
                          const IaRefinement& refinement, P3PSolutions& out) {
  IaProblem pr;
  if (!pr.init(bearings, pattern)) return 0;
  pr.refine = refinement;
  const QuarticRoots roots = solve_quartic(pr.quartic(), 1e-9, refinement.quartic_newton_steps);
  int count = 0;
  for (int r = 0; r < roots.count; ++r)
    count = pr.emit_root(roots.x[r], roots.near_double[r], out, count);
  return count;
}

int solve_inscribed_angle_sampled(const P3PBearings& bearings, const P3PPoints& points,
                                  P3PSolutions& out, int samples) {
  const InscribedAnglePattern pattern = inscribed_angle_pattern(points);
  IaProblem pr;
  if (!pr.init(bearings, pattern)) return 0;
  samples = std::max(samples, 2);
  const double gamma = std::atan2(std::sqrt(pr.sg2), pr.cg);
  const double D = pr.c / std::sqrt(pr.sg2);  // diameter of the inscribed-angle circle
  const double sa = std::sqrt(pr.sa2);
  const double a = std::sqrt(pr.sys.sin);
  ThetaResidual fr{D, gamma, pr.sys.cin, pr.sys.cjn, pr.sa2, pr.sys.sin, pr.sys.sjn, -1};
  // Feasible arc angles: d_i = D sin(theta) <= a / sin(alpha).
  double lo[2], hi[2];
  bool edge_lo[2], edge_hi[2];
  int nint = 0;
  if (D * sa <= a) {
    lo[0] = gamma, hi[0] = M_PI, edge_lo[0] = edge_hi[0] = false, nint = 1;
  } else {
    const double t1 = std::asin(a / (D * sa));
    if (t1 > gamma) lo[nint] = gamma, hi[nint] = t1, edge_lo[nint] = false, edge_hi[nint++] = true;
    const double t2 = M_PI - t1;
    lo[nint] = std::max(gamma, t2), hi[nint] = M_PI;
    edge_lo[nint] = t2 >= gamma, edge_hi[nint++] = false;
  }
  (void)edge_lo, (void)edge_hi;  // the branches join there; no sign change is lost
  int count = 0;
  constexpr int kMax = 256;
  samples = std::min(samples, kMax - 1);
  double th[kMax], fm[kMax], fp[kMax];
  for (int iv = 0; iv < nint; ++iv) {
    for (int k = 0; k <= samples; ++k) {
      th[k] = lo[iv] + (hi[iv] - lo[iv]) * 0.5 * (1.0 - std::cos(M_PI * k / samples));
      fr.s = -1, fm[k] = fr(th[k]);
      fr.s = +1, fp[k] = fr(th[k]);
    }
    // The joined path: F- ascending, then F+ descending; at a feasibility edge both
    // branches take the same value, so walking one branch after the other is continuous.
    for (int s : {-1, +1}) {
      const double* fv = s < 0 ? fm : fp;
      fr.s = s;
      for (int k = 0; k < samples; ++k) {
        if (!(fv[k] * fv[k + 1] < 0 || fv[k + 1] == 0)) continue;
        const double t = illinois(fr, th[k], th[k + 1], fv[k], fv[k + 1]);
        const double di = fr.depth_i(t), dj = fr.depth_j(t), dn = fr.depth_n(t);
        if (!(di > 0)) continue;
        count = pr.emit(dj / di - pr.cg, dn / di, false, out, count);
      }
    }
  }
  return count;
}

TrackingResult track_inscribed_angle(const P3PBearings& bearings, const P3PPoints& points,
                                     const P3PSolution& previous, P3PSolutions& out) {
  return track_inscribed_angle(bearings, inscribed_angle_pattern(points), previous, out);
}

TrackingResult track_inscribed_angle(const P3PBearings& bearings,
                                     const InscribedAnglePattern& pattern,
                                     const P3PSolution& previous, P3PSolutions& out) {
  TrackingResult res;
  IaProblem pr;
  if (!pr.init(bearings, pattern)) return res;
  const double di0 = (previous.R * pattern.pi + previous.t).norm();
  const double dj0 = (previous.R * pattern.pj + previous.t).norm();
  const double dn0 = (previous.R * pattern.pn + previous.t).norm();
  bool ok = di0 > 0 && std::isfinite(dj0 + dn0);
  if (ok) {
    const std::array<double, 5> g = pr.quartic();
    double x = dj0 / di0 - pr.cg;
    const int branch = dn0 / di0 - pr.ca() >= 0 ? 1 : -1;
    bool converged = false;
    for (int it = 0; it < 6 && !converged; ++it) {
      const double gv = (((g[4] * x + g[3]) * x + g[2]) * x + g[1]) * x + g[0];
      const double dg = ((4.0 * g[4] * x + 3.0 * g[3]) * x + 2.0 * g[2]) * x + g[1];
      if (!(dg != 0) || !std::isfinite(gv)) break;
      const double step = gv / dg;
      x -= step;
      converged = std::fabs(step) <= 1e-12 * (1.0 + std::fabs(x));
    }
    const double E = pr.abar * x * x + pr.E0;
    const double B = pr.B1 * x + pr.B0;
    ok = converged && E >= -1e-12;
    if (ok) {
      // Stay on the previous branch: s sqrt(E) = -A/B must have its sign (where the
      // branches meet, B ~ 0, both are the same point and either sign will do).
      const double A = (pr.A2 * x + pr.A1) * x + pr.A0;
      const double sroot = branch * std::sqrt(std::max(0.0, E));
      const bool meet = std::fabs(B) <= 1e-6 * (std::fabs(pr.B0) + std::fabs(pr.B1 * x));
      if (!meet && (-A / B >= 0 ? 1 : -1) != branch && std::fabs(A / B) > 1e-9) ok = false;
      if (ok) ok = pr.emit(x, meet ? pr.ca() + sroot : pr.ca() - A / B, meet, out, 0) == 1;
    }
  }
  if (ok) {
    res.count = 1, res.tracked = true;
    return res;
  }
  res.count = solve_inscribed_angle(bearings, pattern, out);
  return res;
}

}  // namespace tandem::pose
