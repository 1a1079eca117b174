#include "tandem/follower/controller.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::follower {

namespace {

constexpr double kGravity_m_s2 = 9.80665;

// Pattern frame (x back, y right, z up) to the follower body's horizontal axes (x forward,
// y right), the follower turned by relative_yaw_rad (clockwise) from the leader's heading.
Eigen::Vector2d pattern_to_body(const Eigen::Vector3d& v, double relative_yaw_rad) {
  const double lx = -v.x(), ly = v.y();  // leader FRD
  const double c = std::cos(relative_yaw_rad), s = std::sin(relative_yaw_rad);
  return {c * lx + s * ly, -s * lx + c * ly};
}

Eigen::Vector3d body_to_pattern(double bx, double by, double relative_yaw_rad) {
  const double c = std::cos(relative_yaw_rad), s = std::sin(relative_yaw_rad);
  const double lx = c * bx - s * by, ly = s * bx + c * by;
  return {-lx, ly, 0.0};
}

// Tilt fraction that holds speed v_m_s against linear drag: g tan(tilt) = drag v.
double holding_tilt_fraction(double v_m_s, const ControllerConfig& c) {
  return std::atan(c.drag_per_s * v_m_s / kGravity_m_s2) / c.euler_angle_max_rad;
}

}  // namespace

FollowingController::FollowingController(const ControllerConfig& config)
    : config_(config),
      roll_(config.lateral),
      pitch_(config.longitudinal),
      gaz_(config.height),
      yaw_(config.yaw) {}

void FollowingController::reset() {
  roll_.reset();
  pitch_.reset();
  gaz_.reset();
  yaw_.reset();
  has_last_ = false;
  out_ = ControlOutput{};
}

const ControlOutput& FollowingController::update(const FilteredPose& pose, const OwnMotion& own,
                                                 uint64_t now_us) {
  const ControllerConfig& c = config_;
  const double dt_s = has_last_ && now_us > last_us_ ? double(now_us - last_us_) * 1e-6 : 0.0;
  last_us_ = now_us;
  has_last_ = true;
  const bool improved = c.variant == ControllerVariant::Improved;

  Eigen::Vector3d position = pose.position_m;
  double bearing = pose.bearing_rad;
  if (improved) {  // where the follower will be when this command acts
    const double age_s = now_us > pose.capture_us ? double(now_us - pose.capture_us) * 1e-6 : 0.0;
    const double horizon_s = std::min(age_s + c.latency_ms * 1e-3, c.max_prediction_ms * 1e-3);
    position += pose.velocity_m_s * horizon_s;
    bearing += pose.bearing_rate_rad_s * horizon_s;
  }
  out_.used_position_m = position;
  out_.error_m = c.setpoint_m - position;

  const Eigen::Vector2d error_body = pattern_to_body(out_.error_m, pose.yaw_rad);
  const Eigen::Vector2d rate_body = pattern_to_body(pose.velocity_m_s, pose.yaw_rad);
  Eigen::Vector2d feed_forward = Eigen::Vector2d::Zero();
  out_.leader_velocity_m_s.setZero();
  if (improved && own.valid) {
    // Leader velocity = follower velocity - relative velocity (pattern frame, horizontal).
    Eigen::Vector3d leader = body_to_pattern(own.vx_m_s, own.vy_m_s, pose.yaw_rad);
    leader.x() -= pose.velocity_m_s.x();
    leader.y() -= pose.velocity_m_s.y();
    out_.leader_velocity_m_s = leader;
    const Eigen::Vector2d leader_body = pattern_to_body(leader, pose.yaw_rad);
    feed_forward = c.feed_forward_gain * Eigen::Vector2d(holding_tilt_fraction(leader_body.x(), c),
                                                         holding_tilt_fraction(leader_body.y(), c));
  }
  // Pitch: positive is nose up, which flies backwards, so the forward effort is negated.
  out_.pitch = -pitch_.update(error_body.x(), rate_body.x(), dt_s, feed_forward.x());
  out_.roll = roll_.update(error_body.y(), rate_body.y(), dt_s, feed_forward.y());
  out_.gaz = gaz_.update(out_.error_m.z(), pose.velocity_m_s.z(), dt_s);
  // Yaw: the bearing is the error (pattern to the right: turn right); its rate damps.
  out_.yaw_rate = yaw_.update(bearing, -pose.bearing_rate_rad_s, dt_s);
  out_.terms = {roll_.terms(), pitch_.terms(), gaz_.terms(), yaw_.terms()};
  return out_;
}

}  // namespace tandem::follower
