#include "tandem/sim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::sim {

void ErrorAccumulator::add(double ex, double ey, double ez) {
  const double e[3] = {ex, ey, ez};
  for (int i = 0; i < 3; ++i) {
    sum_[i] += e[i];
    sum2_[i] += e[i] * e[i];
    max_[i] = std::max(max_[i], std::fabs(e[i]));
  }
  ++n_;
}

ErrorTable ErrorAccumulator::table() const {
  ErrorTable t;
  t.samples = n_;
  if (n_ == 0) return t;
  for (int i = 0; i < 3; ++i) {
    const double mean = sum_[i] / n_, ms = sum2_[i] / n_;
    t.axis[i].rmse_cm = 100 * std::sqrt(ms);
    t.axis[i].std_cm = 100 * std::sqrt(std::max(0.0, ms - mean * mean));
    t.axis[i].max_cm = 100 * max_[i];
  }
  return t;
}

LeaderTracking leader_tracking(const std::vector<leader_fil::TrackingSample>& samples) {
  ErrorAccumulator truth, odometry;
  for (const leader_fil::TrackingSample& s : samples) {
    const double* sp = s.setpoint_mm;
    truth.add((s.true_mm[0] - sp[0]) / 1000, (s.true_mm[1] - sp[1]) / 1000,
              (s.true_mm[2] - sp[2]) / 1000);
    odometry.add((s.estimate_mm[0] - sp[0]) / 1000, (s.estimate_mm[1] - sp[1]) / 1000,
                 (s.estimate_mm[2] - sp[2]) / 1000);
  }
  return {truth.table(), odometry.table()};
}

std::array<double, 3> paper_rmse_cm(PaperTable t) {
  // Jimenez Lugo, Masselli, Zell: Tables I-IV, RMSE x / y / z in cm.
  switch (t) {
    case PaperTable::PoseI:
      return {0.99, 0.74, 0.64};
    case PaperTable::HoverII:
      return {10.08, 12.70, 2.66};
    case PaperTable::LineIII:
      return {16.76, 43.97, 3.28};
    case PaperTable::CircleIV:
      return {23.83, 18.85, 3.11};
    case PaperTable::None:
      break;
  }
  return {0, 0, 0};
}

bool has_paper(PaperTable t) {
  return t != PaperTable::None;
}

}  // namespace tandem::sim
