#include "tandem/vision/known_radius_circle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::vision {

namespace {

// The band of the circle (r, width) in squared distances: no square root in the loops that
// score each of ~100 candidate centres (std::hypot there was most of a triple's cost).
struct Band {
  float lo2, hi2;
  Band(float r, float width) {
    const float lo = std::max(0.0f, r - width), hi = r + width;
    lo2 = lo * lo;
    hi2 = hi * hi;
  }
};

float distance2(const EdgePoint& p, float cx, float cy) {
  const float dx = p.x - cx, dy = p.y - cy;
  return dx * dx + dy * dy;
}

// A point's part of a centre's score: +1 on the circle, -2 outside it (the region lies
// inside the ball's silhouette), 0 inside.
int point_score(float d2, const Band& b) {
  return int(d2 >= b.lo2) - 3 * int(d2 > b.hi2);  // no branch: hi2 >= lo2
}

// The points on the circle about (cx, cy) and those outside it.
void count_points(const EdgePoint* pts, int n, float cx, float cy, const Band& b, int* on,
                  int* out) {
  *on = *out = 0;
  for (int i = 0; i < n; ++i) {
    const int s = point_score(distance2(pts[i], cx, cy), b);
    *on += s > 0 ? 1 : 0;
    *out += s < 0 ? 1 : 0;
  }
}

// The centre's score (points on the circle minus twice those outside) if it beats `best`,
// else some value <= best: the scan stops once the rest, all on the circle, could not lift
// it above `best` (most candidates lose within the first points; the winner is the same).
int score_above(const EdgePoint* pts, int n, float cx, float cy, const Band& b, int best) {
  int score = 0;
  for (int i = 0; i < n; ++i) {
    score += point_score(distance2(pts[i], cx, cy), b);
    if ((i & 7) == 7 && score + (n - 1 - i) <= best) return best;
  }
  return score;
}

// Gauss-Newton on the points within 2 bands of the circle, radius fixed.
void refine_centre(const EdgePoint* pts, int n, float r, float band, float* cx, float* cy) {
  for (int it = 0; it < 3; ++it) {
    float a = 0, b = 0, c = 0, ex = 0, ey = 0;
    for (int i = 0; i < n; ++i) {
      const float dx = pts[i].x - *cx, dy = pts[i].y - *cy;
      const float d = std::sqrt(dx * dx + dy * dy);  // pixel offsets: no overflow to guard
      if (d <= 0.0f || std::fabs(d - r) > 2.0f * band) continue;
      const float ux = dx / d, uy = dy / d, e = d - r;
      a += ux * ux;
      b += ux * uy;
      c += uy * uy;
      ex += e * ux;
      ey += e * uy;
    }
    const float det = a * c - b * b;
    if (det <= 1e-3f) return;
    *cx += (c * ex - b * ey) / det;
    *cy += (a * ey - b * ex) / det;
  }
}

}  // namespace

KnownRadiusFit known_radius_centre(const EdgePoint* pts, int n, float r, float cx0, float cy0,
                                   float max_shift, float min_inlier_fraction) {
  KnownRadiusFit out;
  if (n < 5 || !(r > 0)) return out;
  const float band = std::max(1.0f, 0.08f * r);
  const Band b(r, band);
  int best = score_above(pts, n, cx0, cy0, b, std::numeric_limits<int>::min());
  float bx = cx0, by = cy0;
  const int stride = std::max(1, n / 16);
  for (const int offset : {n / 2, n / 3, n / 5}) {
    for (int i = 0; i < n; i += stride) {
      const EdgePoint& p = pts[i];
      const EdgePoint& q = pts[(i + std::max(offset, 1)) % n];
      const float mx = 0.5f * (p.x + q.x), my = 0.5f * (p.y + q.y);
      const float hx = 0.5f * (q.x - p.x), hy = 0.5f * (q.y - p.y);
      const float h2 = hx * hx + hy * hy;
      if (h2 < 0.09f * r * r || h2 >= r * r) continue;  // too close (unstable) or too far
      const float t = std::sqrt((r * r - h2) / h2);
      for (const float sign : {-1.0f, 1.0f}) {
        const float cx = mx - sign * t * hy, cy = my + sign * t * hx;
        if (std::hypot(cx - cx0, cy - cy0) > max_shift) continue;
        const int s = score_above(pts, n, cx, cy, b, best);
        if (s > best) {
          best = s;
          bx = cx;
          by = cy;
        }
      }
    }
  }
  refine_centre(pts, n, r, band, &bx, &by);
  if (std::hypot(bx - cx0, by - cy0) > max_shift) return out;
  count_points(pts, n, bx, by, b, &out.inliers, &out.outside);
  out.found = float(out.inliers) >= min_inlier_fraction * float(n);
  out.cx = bx;
  out.cy = by;
  return out;
}

}  // namespace tandem::vision
