#include "tandem/follower/pose_filter.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::follower {

namespace {
// The angle nearest to `reference` that equals `angle` modulo 2 pi (filters on unwrapped yaw).
double unwrap_near(double angle, double reference) {
  return reference + std::remainder(angle - reference, 2 * M_PI);
}
}  // namespace

PoseFilter::PoseFilter(const FilterConfig& config) : config_(config) {
  for (int i = 0; i < 3; ++i) {
    position_[i] = LowPassFilter(config.position_cutoff_hz);
    velocity_[i] = LowPassFilter(config.velocity_cutoff_hz);
  }
  yaw_ = LowPassFilter(config.yaw_cutoff_hz);
  bearing_ = LowPassFilter(config.yaw_cutoff_hz);
  bearing_rate_ = LowPassFilter(config.velocity_cutoff_hz);
}

void PoseFilter::reset() {
  state_ = FilteredPose{};
}

const FilteredPose& PoseFilter::update(const Eigen::Vector3d& position_m, double yaw_rad,
                                       double bearing_rad, uint64_t capture_us) {
  const bool gap = !state_.valid || capture_us <= state_.capture_us ||
                   double(capture_us - state_.capture_us) > config_.reset_after_ms * 1e3;
  if (gap) {  // (re)start at the measurement, at rest
    state_.valid = true;
    state_.capture_us = capture_us;
    state_.position_m = position_m;
    state_.velocity_m_s.setZero();
    state_.yaw_rad = std::remainder(yaw_rad, 2 * M_PI);
    state_.bearing_rad = bearing_rad;
    state_.bearing_rate_rad_s = 0;
    for (int i = 0; i < 3; ++i) {
      position_[i].reset_to(position_m[i]);
      velocity_[i].reset_to(0);
    }
    yaw_.reset_to(state_.yaw_rad);
    bearing_.reset_to(bearing_rad);
    bearing_rate_.reset_to(0);
    return state_;
  }
  const double dt_s = double(capture_us - state_.capture_us) * 1e-6;
  state_.capture_us = capture_us;
  if (config_.kind == FilterKind::AlphaBeta) {
    update_alpha_beta(position_m, dt_s);
  } else {
    update_low_pass(position_m, dt_s);
  }
  const double yaw = yaw_.update(unwrap_near(yaw_rad, yaw_.value()), dt_s);
  state_.yaw_rad = std::remainder(yaw, 2 * M_PI);
  const double previous_bearing = state_.bearing_rad;
  state_.bearing_rad = bearing_.update(bearing_rad, dt_s);
  state_.bearing_rate_rad_s =
      bearing_rate_.update((state_.bearing_rad - previous_bearing) / dt_s, dt_s);
  return state_;
}

void PoseFilter::update_low_pass(const Eigen::Vector3d& position_m, double dt_s) {
  for (int i = 0; i < 3; ++i) {
    const double previous = state_.position_m[i];
    state_.position_m[i] = position_[i].update(position_m[i], dt_s);
    state_.velocity_m_s[i] = velocity_[i].update((state_.position_m[i] - previous) / dt_s, dt_s);
  }
}

// Critically damped constant-velocity tracker of bandwidth wn: the continuous observer
// x' = v + 2 wn (z - x), v' = wn^2 (z - x), stepped once per frame.
void PoseFilter::update_alpha_beta(const Eigen::Vector3d& position_m, double dt_s) {
  const double wn_dt = 2 * M_PI * config_.position_cutoff_hz * dt_s;
  const double alpha = std::min(1.0, 2 * wn_dt);
  const double beta = std::min(1.0, wn_dt * wn_dt);
  for (int i = 0; i < 3; ++i) {
    const double predicted = state_.position_m[i] + state_.velocity_m_s[i] * dt_s;
    const double residual = position_m[i] - predicted;
    state_.position_m[i] = predicted + alpha * residual;
    state_.velocity_m_s[i] += beta / dt_s * residual;
  }
}

FilteredPose PoseFilter::predict(uint64_t at_us) const {
  FilteredPose p = state_;
  if (!p.valid || at_us <= p.capture_us) return p;
  const double dt_s = double(at_us - p.capture_us) * 1e-6;
  p.position_m += p.velocity_m_s * dt_s;
  p.bearing_rad += p.bearing_rate_rad_s * dt_s;
  return p;
}

}  // namespace tandem::follower
