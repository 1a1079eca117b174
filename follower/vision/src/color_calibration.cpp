#include "tandem/vision/color_calibration.hpp"

#include <algorithm>

namespace tandem::vision {

ColorLut lut_from_histogram(const ColorHistogram& h, const CalibrationOptions& o,
                            CalibrationReport* report) {
  CalibrationReport rep;
  ColorLut lut;
  const double np = double(std::max<uint64_t>(1, h.positives));
  const double nn = double(std::max<uint64_t>(1, h.negatives));
  for (int i = 0; i < ColorLut::kSize; ++i) {
    const uint32_t p = h.positive[static_cast<size_t>(i)];
    const uint32_t n = h.negative[static_cast<size_t>(i)];
    if (p == 0) continue;
    const bool typical = double(p) / np >= o.min_likelihood_ratio * double(n) / nn;
    if (p >= o.min_positive && typical) {
      lut.set(i, true);
      ++rep.accepted_bins;
    } else if (!typical) {
      ++rep.rejected_bins;
    }
  }
  for (int step = 0; step < o.grow_steps; ++step) {
    ColorLut grown = lut;
    for (int i = 0; i < ColorLut::kSize; ++i) {
      if (!lut[i]) continue;
      const int c[3] = {i >> 10, (i >> 5) & 31, i & 31};
      for (int axis = 0; axis < 3; ++axis) {
        for (int d = -1; d <= 1; d += 2) {
          int n[3] = {c[0], c[1], c[2]};
          n[axis] += d;
          if (n[axis] < 0 || n[axis] > 31) continue;
          const int j = (n[0] << 10) | (n[1] << 5) | n[2];
          if (!grown[j] && h.negative[static_cast<size_t>(j)] == 0) {
            grown.set(j, true);
            ++rep.grown_bins;
          }
        }
      }
    }
    lut = grown;
  }
  uint64_t pin = 0, nin = 0;
  for (int i = 0; i < ColorLut::kSize; ++i) {
    if (!lut[i]) continue;
    pin += h.positive[static_cast<size_t>(i)];
    nin += h.negative[static_cast<size_t>(i)];
  }
  rep.positive_coverage = h.positives ? double(pin) / double(h.positives) : 0.0;
  rep.negative_leak = h.negatives ? double(nin) / double(h.negatives) : 0.0;
  if (report) *report = rep;
  return lut;
}

}  // namespace tandem::vision
