// Sub-pixel edges of one line of colour projections (a row or column through a region):
// where the projection crosses the half level between inside and background. Private to
// tandem_vision (detector.cpp); inline, as they run for every row and column measured.
#pragma once

#include <algorithm>
#include <cmath>

namespace tandem::vision::detail {

// Crossing of level h going outwards from index `in` (s[in] >= h) towards `stop`
// (exclusive bound, step -1 or +1). Returns NaN if none.
inline float crossing(const float* s, int in, int stop, int dir, float h) {
  int k = in + dir;
  while (k != stop && s[k] >= h)
    k += dir;
  if (k == stop) return NAN;
  const int inner = k - dir;  // s[inner] >= h > s[k]
  const float t = (s[inner] - h) / (s[inner] - s[k]);
  return float(inner) + float(dir) * t;
}

// Edges of one line of projections s[0..n) around the region's extreme cells `a` and `b`
// (its first and last LUT member on this line). Each edge is where s crosses the half
// level between the inside peak next to it and the background two to three cells out,
// so neither shading nor a different neighbour on each side moves it. NaN where the
// step is lower than `min_step`. *brighter: the right step's height minus the left one's
// when both were measured, else 0 (a ball's lit limb is a higher step than its terminator).
inline void line_edges(const float* s, int n, int a, int b, float min_step, float* left,
                       float* right, float* brighter) {
  *left = *right = NAN;
  *brighter = 0;
  float step_l = 0;
  if (a - 2 >= 0) {
    const float in = std::max(s[a], s[std::min(a + 1, b)]);
    const float out = a - 3 >= 0 ? std::min(s[a - 2], s[a - 3]) : s[a - 2];
    const float h = 0.5f * (in + out);
    const int start = s[a] >= h ? a : a + 1;
    if (in - out >= min_step && start <= b) *left = crossing(s, start, -1, -1, h);
    step_l = in - out;
  }
  if (b + 2 < n) {
    const float in = std::max(s[b], s[std::max(b - 1, a)]);
    const float out = b + 3 < n ? std::min(s[b + 2], s[b + 3]) : s[b + 2];
    const float h = 0.5f * (in + out);
    const int start = s[b] >= h ? b : b - 1;
    if (in - out >= min_step && start >= a) *right = crossing(s, start, n, +1, h);
    if (std::isfinite(*left) && std::isfinite(*right)) *brighter = (in - out) - step_l;
  }
}

}  // namespace tandem::vision::detail
