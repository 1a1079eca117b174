// Errors in the paper's table format: RMSE, standard deviation and maximum of the
// absolute error per axis (x, y, z of the pattern frame), in cm.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tandem/leader_fil/tracking.hpp"
#include "tandem/sim/scenario.hpp"

namespace tandem::sim {

struct AxisStats {
  double rmse_cm = 0, std_cm = 0, max_cm = 0;
};

struct ErrorTable {
  size_t samples = 0;
  std::array<AxisStats, 3> axis;  // x, y, z
};

// Accumulates error vectors (m).
class ErrorAccumulator {
 public:
  void add(double ex_m, double ey_m, double ez_m);
  ErrorTable table() const;

 private:
  size_t n_ = 0;
  std::array<double, 3> sum_{0, 0, 0}, sum2_{0, 0, 0}, max_{0, 0, 0};
};

// The leader's own tracking of its figure over the Fly phase (firmware world frame: x
// forward, y right at mission start, z height): its true position and its odometry
// estimate, each against the commanded trajectory.
struct LeaderTracking {
  ErrorTable truth;     // true position - setpoint
  ErrorTable odometry;  // odometry estimate (measured height) - setpoint
};
LeaderTracking leader_tracking(const std::vector<leader_fil::TrackingSample>& samples);

// The paper's published RMSE per axis (cm) for a table; empty for PaperTable::None. The
// paper's std and max columns are not reproduced here (only RMSE is quoted).
std::array<double, 3> paper_rmse_cm(PaperTable t);
bool has_paper(PaperTable t);

}  // namespace tandem::sim
