// First-order low-pass filter with a cut-off in hertz, exact for any step length
// (alpha = 1 - exp(-2 pi fc dt)), so frames arriving late or early are weighted right.
#pragma once

namespace tandem::follower {

class LowPassFilter {
 public:
  LowPassFilter() = default;
  explicit LowPassFilter(double cutoff_hz) : cutoff_hz_(cutoff_hz) {}

  // The first sample after construction or reset() passes through unchanged.
  double update(double x, double dt_s);
  void reset() { primed_ = false; }
  void reset_to(double y) {
    y_ = y;
    primed_ = true;
  }

  double value() const { return y_; }
  bool primed() const { return primed_; }
  double cutoff_hz() const { return cutoff_hz_; }

 private:
  double cutoff_hz_ = 0;  // <= 0: no filtering
  double y_ = 0;
  bool primed_ = false;
};

}  // namespace tandem::follower
