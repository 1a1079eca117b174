#include "tandem/render/random.hpp"

namespace tandem::render {

FastNormal::FastNormal() {
  // Quantiles by bisection on Phi(x) = erfc(-x / sqrt 2) / 2.
  auto quantile = [](double p) {
    double lo = -10, hi = 10;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  double t[4097];
  for (int i = 0; i <= 4096; ++i)
    t[i] = quantile((double(i) + 0.5) / 4097.0);
  // Variance of the piecewise-uniform distribution this table defines.
  double var = 0;
  for (int i = 0; i < 4096; ++i)
    var += (t[i] * t[i] + t[i] * t[i + 1] + t[i + 1] * t[i + 1]) / 3.0;
  var /= 4096.0;
  const double k = 1.0 / std::sqrt(var);
  for (int i = 0; i <= 4096; ++i)
    table_[i] = float(t[i] * k);
}

const FastNormal& FastNormal::instance() {
  static const FastNormal n;
  return n;
}

}  // namespace tandem::render
