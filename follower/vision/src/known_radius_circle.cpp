#include "tandem/vision/known_radius_circle.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::vision {

namespace {

// Points on the circle (c, r) minus twice those outside it; *on counts the former, *out the
// latter. Squared distances against the band's squared bounds: no square root in the loop
// that scores each of ~100 candidate centres (it ran std::hypot, most of a triple's cost).
int score_centre(const EdgePoint* pts, int n, float cx, float cy, float r, float band, int* on,
                 int* out = nullptr) {
  const float lo = std::max(0.0f, r - band), hi = r + band;
  const float lo2 = lo * lo, hi2 = hi * hi;
  int in_band = 0, outside = 0;
  for (int i = 0; i < n; ++i) {
    const float dx = pts[i].x - cx, dy = pts[i].y - cy;
    const float d2 = dx * dx + dy * dy;
    in_band += d2 >= lo2 && d2 <= hi2 ? 1 : 0;
    outside += d2 > hi2 ? 1 : 0;
  }
  *on = in_band;
  if (out != nullptr) *out = outside;
  return in_band - 2 * outside;
}

// score_centre's score if it beats `best`, else some value <= best: the scan of the
// points stops once the rest, all on the circle, could not lift it above `best` (most
// candidates lose within the first points; the winner is the same).
int score_above(const EdgePoint* pts, int n, float cx, float cy, float lo2, float hi2, int best) {
  int score = 0;
  for (int i = 0; i < n; ++i) {
    const float dx = pts[i].x - cx, dy = pts[i].y - cy;
    const float d2 = dx * dx + dy * dy;
    score += d2 > hi2 ? -2 : d2 >= lo2 ? 1 : 0;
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
      const float d = std::hypot(dx, dy);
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
  int on = 0;
  int best = score_centre(pts, n, cx0, cy0, r, band, &on);
  const float lo = std::max(0.0f, r - band), hi = r + band, lo2 = lo * lo, hi2 = hi * hi;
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
        const int s = score_above(pts, n, cx, cy, lo2, hi2, best);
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
  score_centre(pts, n, bx, by, r, band, &out.inliers, &out.outside);
  out.found = float(out.inliers) >= min_inlier_fraction * float(n);
  out.cx = bx;
  out.cy = by;
  return out;
}

}  // namespace tandem::vision
