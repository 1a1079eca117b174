// Building a colour LUT from labelled samples: colours inside the balls are positives,
// colours well away from them negatives. A bin is the marker's if it holds enough
// positives and is far more typical of the balls than of the background (likelihood
// ratio of the two sample densities); the accepted set then grows into neighbouring bins
// that no negative sample ever fell into (shades the samples did not happen to cover).
#pragma once

#include <stdint.h>

#include <vector>

#include "tandem/vision/color_lut.hpp"

namespace tandem::vision {

struct ColorHistogram {
  std::vector<uint32_t> positive = std::vector<uint32_t>(ColorLut::kSize, 0);
  std::vector<uint32_t> negative = std::vector<uint32_t>(ColorLut::kSize, 0);
  uint64_t positives = 0, negatives = 0;

  // 8-bit camera RGB.
  void add(int r, int g, int b, bool marker) {
    const auto i = static_cast<size_t>(ColorLut::index(r, g, b));
    if (marker) {
      ++positive[i];
      ++positives;
    } else {
      ++negative[i];
      ++negatives;
    }
  }
};

struct CalibrationOptions {
  uint32_t min_positive = 2;         // samples a bin needs to be accepted
  double min_likelihood_ratio = 10;  // accepted if pos / all pos >= ratio * neg / all neg
  int grow_steps = 2;                // dilation rounds (6-neighbourhood) into negative-free bins
};

struct CalibrationReport {
  int accepted_bins = 0;         // from the samples
  int grown_bins = 0;            // added by growing
  int rejected_bins = 0;         // had positives but too many negatives
  double positive_coverage = 0;  // fraction of positive samples in marked bins
  double negative_leak = 0;      // fraction of negative samples in marked bins
};

ColorLut lut_from_histogram(const ColorHistogram& h, const CalibrationOptions& options,
                            CalibrationReport* report = nullptr);

}  // namespace tandem::vision
