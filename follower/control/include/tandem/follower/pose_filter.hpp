// Filters the relative pose stream (the follower in the leader's pattern frame) into a
// position, a velocity and a yaw for the controller. Two kinds:
//   LowPass   the paper's: first-order low-pass on position and yaw, velocity from the
//             difference of filtered positions, low-passed again;
//   AlphaBeta a constant-velocity (alpha-beta) tracker with a critically damped
//             bandwidth: no steady lag on a leader moving at constant speed.
// Both can predict forward (latency compensation). Time is the frames' capture time (us).
#pragma once

#include <stdint.h>

#include <Eigen/Core>

#include "tandem/follower/low_pass_filter.hpp"

namespace tandem::follower {

enum class FilterKind : uint8_t { LowPass, AlphaBeta };

struct FilterConfig {
  FilterKind kind = FilterKind::LowPass;
  double position_cutoff_hz = 4.0;  // LowPass: position; AlphaBeta: tracker bandwidth
  double velocity_cutoff_hz = 2.0;  // LowPass: the differenced velocity
  double yaw_cutoff_hz = 6.0;       // relative yaw and pattern bearing
  double reset_after_ms = 300;      // a gap longer than this restarts the filter
};

struct FilteredPose {
  bool valid = false;
  uint64_t capture_us = 0;                                 // of the last pose that went in
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // follower in pattern frame
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();  // its rate, pattern frame
  double yaw_rad = 0;      // relative yaw (leader_from_follower, FRD, clockwise positive)
  double bearing_rad = 0;  // pattern centre's azimuth in the follower body, right positive
  double bearing_rate_rad_s = 0;
};

class PoseFilter {
 public:
  PoseFilter() = default;
  explicit PoseFilter(const FilterConfig& config);

  const FilteredPose& update(const Eigen::Vector3d& position_m, double yaw_rad, double bearing_rad,
                             uint64_t capture_us);
  // The state extrapolated to `at_us` at constant velocity (a copy; the filter is unchanged).
  FilteredPose predict(uint64_t at_us) const;
  void reset();

  const FilteredPose& state() const { return state_; }
  const FilterConfig& config() const { return config_; }

 private:
  void update_low_pass(const Eigen::Vector3d& position_m, double dt_s);
  void update_alpha_beta(const Eigen::Vector3d& position_m, double dt_s);

  FilterConfig config_;
  FilteredPose state_;
  LowPassFilter position_[3], velocity_[3], yaw_, bearing_, bearing_rate_;
};

}  // namespace tandem::follower
