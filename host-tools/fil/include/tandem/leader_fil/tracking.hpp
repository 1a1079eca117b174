// Tracking analysis of a flown figure: every TrajectoryStatus of the Fly phase matched to
// the NavState it was computed from, so setpoint, odometry estimate and the model's true
// position (in the firmware's world frame) refer to the same instant.
#pragma once

#include <cstddef>

#include "tandem/leader_fil/rig.hpp"

namespace tandem::leader_fil {

struct TrackingStats {
  size_t samples = 0;
  double max_estimate_mm = 0, rms_estimate_mm = 0;  // |odometry estimate - setpoint|
  double max_true_mm = 0, rms_true_mm = 0;          // |true position - setpoint|
  double max_odometry_mm = 0;                       // |true position - estimate| (drift)
  double max_alt_mm = 0;                            // |measured height - setpoint height|
  double max_yaw_mrad = 0;                          // |estimated yaw - setpoint yaw|
};

// Statuses in state Fly; requires rig.frame (a started mission).
TrackingStats tracking(const Rig& rig);

}  // namespace tandem::leader_fil
