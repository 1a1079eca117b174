// The gap between two members of a triple: between two balls there is background, while
// two pieces of one clutter object (a dim rod the grow box broke up) have the object
// between them. Private to tandem_vision (detector.cpp); a template, as it reads cells.
#pragma once

#include <algorithm>
#include <cmath>

#include "tandem/vision/detector.hpp"

namespace tandem::vision::detail {

struct Disc {
  float x_px, y_px, radius_px;
};

// The mean colour of up to max_samples cells spread along the segment between the two
// discs' rims, margin_px inside each end (the blurred rim), or of its midpoint alone when
// the rims are closer than that, against the line from bg to fg (colours in the cells'
// native space). NaN if fg and bg are one colour.
template <class Cells>
GapColour gap_colour(const Cells& cells, int cw, int ch, const Disc& a, const Disc& b,
                     const float fg[3], const float bg[3], float margin_px, int max_samples) {
  const float d[3] = {fg[0] - bg[0], fg[1] - bg[1], fg[2] - bg[2]};
  const float dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const float dx = b.x_px - a.x_px, dy = b.y_px - a.y_px;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (!(dd > 0.0f) || !(len > 0.0f)) return {NAN, NAN};
  float t0 = (a.radius_px + margin_px) / len, t1 = 1.0f - (b.radius_px + margin_px) / len;
  if (t1 < t0) t0 = t1 = 0.5f * ((a.radius_px / len) + 1.0f - b.radius_px / len);
  // One sample per cell (2 px) of the gap, at most max_samples.
  const int n = std::clamp(int((t1 - t0) * len * 0.5f) + 1, 1, max_samples);
  int sum[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const float t = n == 1 ? 0.5f * (t0 + t1) : t0 + (t1 - t0) * float(i) / float(n - 1);
    const int qx = std::clamp(int(std::floor(0.5f * (a.x_px + t * dx))), 0, cw - 1);
    const int qy = std::clamp(int(std::floor(0.5f * (a.y_px + t * dy))), 0, ch - 1);
    int c[3];
    cells.colour(cells.cell(qx, qy), c);
    sum[0] += c[0], sum[1] += c[1], sum[2] += c[2];
  }
  float e[3];
  for (int k = 0; k < 3; ++k)
    e[k] = float(sum[k]) / float(n) - bg[k];
  const float along = (e[0] * d[0] + e[1] * d[1] + e[2] * d[2]) / dd;
  float off2 = 0.0f;
  for (int k = 0; k < 3; ++k)
    off2 += (e[k] - along * d[k]) * (e[k] - along * d[k]);
  return {along, std::sqrt(off2 / dd)};
}

}  // namespace tandem::vision::detail
