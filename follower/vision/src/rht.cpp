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
constexpr int kMaxSamples = 256;
}  // namespace

RhtResult rht_circle_test(const EdgePoint* p, int n, float c0x, float c0y, float r0, uint32_t seed,
                          const RhtConfig& cfg) {
  RhtResult res;
  if (n < 3 || r0 <= 0) return res;
  const int k_samples = std::clamp(cfg.samples, 1, kMaxSamples);
  Cell cells[kMaxSamples];
  int n_cells = 0;
  Rng rng{seed * 2654435761u ^ 0x9E3779B9u};
  if (rng.s == 0) rng.s = 1;
  const float tau = std::max(float(cfg.min_tolerance), float(cfg.vote_tolerance) * r0);
  const float r_lo = float(cfg.radius_min) * r0, r_hi = float(cfg.radius_max) * r0;
  const float c_tol2 = float(cfg.centre_tolerance * cfg.centre_tolerance) * r0 * r0;
  const float spread2 = float(cfg.min_spread * cfg.min_spread) * r0 * r0;
  int draws = 0;
  for (int k = 0; k < k_samples; ++k) {
    int i, j, l;
    for (;;) {
      // Three distinct indices.
      i = rng.below(n);
      j = rng.below(n - 1);
      if (j >= i) ++j;
      l = rng.below(n - 2);
      const int lo = std::min(i, j), hi = std::max(i, j);
      if (l >= lo) ++l;
      if (l >= hi) ++l;
      if (++draws >= 4 * k_samples) break;
      auto d2 = [&](int a, int b) {
        const float dx = p[a].x - p[b].x, dy = p[a].y - p[b].y;
        return dx * dx + dy * dy;
      };
      if (d2(i, j) >= spread2 && d2(i, l) >= spread2 && d2(j, l) >= spread2) break;
    }
    const float ax = p[j].x - p[i].x, ay = p[j].y - p[i].y;
    const float bx = p[l].x - p[i].x, by = p[l].y - p[i].y;
    const float d = 2.0f * (ax * by - ay * bx);
    if (std::fabs(d) <= 1e-3f * (ax * ax + ay * ay + bx * bx + by * by)) continue;  // collinear
    const float a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
    const float ux = (by * a2 - ay * b2) / d, uy = (ax * b2 - bx * a2) / d;
    const float r = std::sqrt(ux * ux + uy * uy);
    const float ca = p[i].x + ux, cb = p[i].y + uy;
    if (r <= r_lo || r >= r_hi) continue;
    if ((ca - c0x) * (ca - c0x) + (cb - c0y) * (cb - c0y) >= c_tol2) continue;
    int m = 0;
    for (; m < n_cells; ++m) {
      Cell& c = cells[m];
      if (std::fabs(c.a - ca) <= tau && std::fabs(c.b - cb) <= tau && std::fabs(c.r - r) <= tau) {
        const float w = 1.0f / float(c.votes + 1);
        c.a += (ca - c.a) * w;
        c.b += (cb - c.b) * w;
        c.r += (r - c.r) * w;
        ++c.votes;
        break;
      }
    }
    if (m == n_cells) cells[n_cells++] = {ca, cb, r, 1};
  }
  if (n_cells == 0) return res;
  const Cell* best = &cells[0];
  for (int m = 1; m < n_cells; ++m) {
    if (cells[m].votes > best->votes) best = &cells[m];
  }
  const float tol = std::max(float(cfg.min_tolerance), float(cfg.inlier_tolerance) * best->r);
  const float in_lo = std::max(0.0f, best->r - tol), in_hi = best->r + tol;
  const float lo2 = in_lo * in_lo, hi2 = in_hi * in_hi;
  int inliers = 0;
  for (int q = 0; q < n; ++q) {
    const float dx = p[q].x - best->a, dy = p[q].y - best->b;
    const float d2 = dx * dx + dy * dy;
    inliers += (d2 >= lo2 && d2 <= hi2) ? 1 : 0;
  }
  res.cx = best->a;
  res.cy = best->b;
  res.r = best->r;
  res.vote_fraction = float(best->votes) / float(k_samples);
  res.inlier_fraction = float(inliers) / float(n);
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
