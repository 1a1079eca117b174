// Tracking analysis of a flown figure: every TrajectoryStatus of the Fly phase matched to
// the NavState it was computed from, so setpoint, odometry estimate and the model's true
// position (in the firmware's world frame) refer to the same instant.
#pragma once

#include <cstddef>
#include <vector>

#include "tandem/leader_fil/rig.hpp"

namespace tandem::leader_fil {

// One matched instant, in the firmware's world frame (x forward, y right at mission
// start; z = height above ground).
struct TrackingSample {
  double t_s = 0;
  double setpoint_mm[3] = {0, 0, 0};  // x, y, height
  double estimate_mm[3] = {0, 0, 0};  // odometry x, y; measured height
  double true_mm[3] = {0, 0, 0};      // the model's position when the NavState was taken
  double yaw_error_mrad = 0;          // estimated - setpoint yaw, shortest turn
};

// Statuses in state Fly that follow a completely received NavState; requires rig.frame
// (a started mission).
std::vector<TrackingSample> tracking_samples(const Rig& rig);

struct TrackingStats {
  size_t samples = 0;
  double max_estimate_mm = 0, rms_estimate_mm = 0;  // |odometry estimate - setpoint|
  double max_true_mm = 0, rms_true_mm = 0;          // |true position - setpoint|
  double max_odometry_mm = 0;                       // |true position - estimate| (drift)
  double max_alt_mm = 0;                            // |measured height - setpoint height|
  double max_yaw_mrad = 0;                          // |estimated yaw - setpoint yaw|
};

// Horizontal norms of tracking_samples(rig).
TrackingStats tracking(const Rig& rig);

}  // namespace tandem::leader_fil
