#include "tandem/vision/rht.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::vision {

namespace {
struct Rng {
  uint32_t s;
  uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
  // Uniform in [0, n) by multiply-shift (no division).
  int below(int n) { return static_cast<int>((uint64_t(next()) * uint32_t(n)) >> 32); }
};

struct Cell {
  float a, b, r;  // running means
  int votes;
};
struct Circle {
  float a, b, r;
};
constexpr int kMaxSamples = 256;

// The loops below do not branch on what a random triple or its circle turned out to be
// (bitwise & and selects instead): on a region not seen before each such branch is a coin
// toss for the predictor, and the mispredictions were most of the test's cost on a new frame.

// k index triples of three distinct points, each redrawn while two of them are closer than
// sqrt(spread2), but at most 4 k draws in all (the last ones are then kept as they come).
void draw_triples(const EdgePoint* p, int n, int k, float spread2, Rng& rng, int (*t)[3]) {
  auto d2 = [&](int a, int b) {
    const float dx = p[a].x - p[b].x, dy = p[a].y - p[b].y;
    return dx * dx + dy * dy;
  };
  int draws = 0;
  for (int m = 0; m < k;) {
    const int i = rng.below(n);
    int j = rng.below(n - 1);
    j += j >= i ? 1 : 0;
    int l = rng.below(n - 2);
    const int lo = i < j ? i : j, hi = i + j - lo;
    l += l >= lo ? 1 : 0;
    l += l >= hi ? 1 : 0;
    const bool last = ++draws >= 4 * k;
    t[m][0] = i, t[m][1] = j, t[m][2] = l;
    m += int(last) |
         (int(d2(i, j) >= spread2) & int(d2(i, l) >= spread2) & int(d2(j, l) >= spread2));
  }
}

// The circle through the three points, and whether it is a candidate: not collinear, radius
// in (r_lo, r_hi), centre within sqrt(c_tol2) of (c0x, c0y).
bool circle_through(const EdgePoint& pi, const EdgePoint& pj, const EdgePoint& pl, float c0x,
                    float c0y, float r_lo, float r_hi, float c_tol2, Circle* out) {
  const float ax = pj.x - pi.x, ay = pj.y - pi.y;
  const float bx = pl.x - pi.x, by = pl.y - pi.y;
  const float d = 2.0f * (ax * by - ay * bx);
  const bool collinear = std::fabs(d) <= 1e-3f * (ax * ax + ay * ay + bx * bx + by * by);
  const float a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
  const float ux = (by * a2 - ay * b2) / d, uy = (ax * b2 - bx * a2) / d;  // any if collinear
  const float r = std::sqrt(ux * ux + uy * uy);
  const float ca = pi.x + ux, cb = pi.y + uy;
  const float off2 = (ca - c0x) * (ca - c0x) + (cb - c0y) * (cb - c0y);
  *out = {ca, cb, r};
  return !(collinear | (r <= r_lo) | (r >= r_hi) | (off2 >= c_tol2));
}

// The candidate's vote: into the first cell within tau of it on a, b and r (running means),
// or a new cell. Returns the cell count.
int vote(const Circle& q, float tau, Cell* cells, int n_cells) {
  int m = 0;
  for (; m < n_cells; ++m) {  // one branch per cell, mostly "no"
    const Cell& e = cells[m];
    if (int(std::fabs(e.a - q.a) <= tau) & int(std::fabs(e.b - q.b) <= tau) &
        int(std::fabs(e.r - q.r) <= tau)) {
      break;
    }
  }
  const bool fresh = m == n_cells;
  Cell e = fresh ? Cell{q.a, q.b, q.r, 0} : cells[m];  // a new cell's mean becomes q exactly
  const float w = 1.0f / float(e.votes + 1);
  e.a += (q.a - e.a) * w;
  e.b += (q.b - e.b) * w;
  e.r += (q.r - e.r) * w;
  ++e.votes;
  cells[m] = e;
  return n_cells + int(fresh);
}

// The points on the circle, within tol of its radius.
int inliers_of(const EdgePoint* p, int n, const Cell& c, float tol) {
  const float in_lo = std::max(0.0f, c.r - tol), in_hi = c.r + tol;
  const float lo2 = in_lo * in_lo, hi2 = in_hi * in_hi;
  int inliers = 0;
  for (int q = 0; q < n; ++q) {
    const float dx = p[q].x - c.a, dy = p[q].y - c.b;
    const float d2 = dx * dx + dy * dy;
    inliers += int(d2 >= lo2) & int(d2 <= hi2);
  }
  return inliers;
}
}  // namespace

RhtResult rht_circle_test(const EdgePoint* p, int n, float c0x, float c0y, float r0, uint32_t seed,
                          const RhtConfig& cfg) {
  RhtResult res;
  if (n < 3 || r0 <= 0) return res;
  const int k_samples = std::clamp(cfg.samples, 1, kMaxSamples);
  Rng rng{seed * 2654435761u ^ 0x9E3779B9u};
  if (rng.s == 0) rng.s = 1;
  const float tau = std::max(float(cfg.min_tolerance), float(cfg.vote_tolerance) * r0);
  const float r_lo = float(cfg.radius_min) * r0, r_hi = float(cfg.radius_max) * r0;
  const float c_tol2 = float(cfg.centre_tolerance * cfg.centre_tolerance) * r0 * r0;
  const float spread2 = float(cfg.min_spread * cfg.min_spread) * r0 * r0;
  int t[kMaxSamples][3];
  draw_triples(p, n, k_samples, spread2, rng, t);
  Circle cand[kMaxSamples];
  int n_cand = 0;
  for (int k = 0; k < k_samples; ++k) {  // the candidates, in draw order
    n_cand += int(circle_through(p[t[k][0]], p[t[k][1]], p[t[k][2]], c0x, c0y, r_lo, r_hi, c_tol2,
                                 &cand[n_cand]));
  }
  Cell cells[kMaxSamples + 1];  // one spare: vote() fills a new cell in place
  int n_cells = 0;
  for (int k = 0; k < n_cand; ++k)
    n_cells = vote(cand[k], tau, cells, n_cells);
  if (n_cells == 0) return res;
  const Cell* best = &cells[0];
  for (int m = 1; m < n_cells; ++m) {
    if (cells[m].votes > best->votes) best = &cells[m];
  }
  const float tol = std::max(float(cfg.min_tolerance), float(cfg.inlier_tolerance) * best->r);
  res.cx = best->a;
  res.cy = best->b;
  res.r = best->r;
  res.vote_fraction = float(best->votes) / float(k_samples);
  res.inlier_fraction = float(inliers_of(p, n, *best, tol)) / float(n);
  res.round =
      res.vote_fraction >= cfg.min_vote_fraction && res.inlier_fraction >= cfg.min_inlier_fraction;
  return res;
}

float normalize_moments(EdgePoint* p, int n, float* mean_x, float* mean_y) {
  double mx = 0, my = 0;
  for (int i = 0; i < n; ++i) {
    mx += p[i].x;
    my += p[i].y;
  }
  mx /= std::max(1, n);
  my /= std::max(1, n);
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = 0; i < n; ++i) {
    const double dx = p[i].x - mx, dy = p[i].y - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  *mean_x = float(mx);
  *mean_y = float(my);
  // Eigen-decomposition of [[sxx, sxy], [sxy, syy]].
  const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
  if (n < 3 || !(l2 > 0)) return 1.0f;
  const double th = 0.5 * std::atan2(2 * sxy, sxx - syy);  // major axis direction
  const double c = std::cos(th), s = std::sin(th);
  // Scale the major axis down and the minor axis up by sqrt(l1 / l2)^(1/2): the area of
  // the figure is kept.
  const double k1 = std::pow(l2 / l1, 0.25), k2 = 1.0 / k1;
  for (int i = 0; i < n; ++i) {
    const double dx = p[i].x - mx, dy = p[i].y - my;
    const double u = (c * dx + s * dy) * k1, v = (-s * dx + c * dy) * k2;
    p[i].x = float(mx + c * u - s * v);
    p[i].y = float(my + s * u + c * v);
  }
  return float(std::sqrt(l1 / l2));
}

}  // namespace tandem::vision
