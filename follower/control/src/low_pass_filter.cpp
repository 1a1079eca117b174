#include "tandem/follower/low_pass_filter.hpp"

#include <cmath>

namespace tandem::follower {

double LowPassFilter::update(double x, double dt_s) {
  if (!primed_ || cutoff_hz_ <= 0) {
    y_ = x;
    primed_ = true;
    return y_;
  }
  // Exact discretisation of dy/dt = 2 pi fc (x - y) with x held over the step.
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * cutoff_hz_ * (dt_s > 0 ? dt_s : 0.0));
  y_ += alpha * (x - y_);
  return y_;
}

}  // namespace tandem::follower
