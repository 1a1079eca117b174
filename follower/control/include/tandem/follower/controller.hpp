// The following controller (docs/follower.md, control): three PIDs and a fast yaw PD on
// the filtered relative pose, outputs in the AR.Drone's PCMD fractions.
//   roll   <- lateral error (follower body y, m)       fraction of euler_angle_max
//   pitch  <- longitudinal error (body x, m), negated  (nose down flies forward)
//   gaz    <- height error (pattern z, m)              fraction of control_vz_max
//   yaw    <- bearing of the pattern centre (rad): PD keeping the pattern centred,
//             fraction of control_yaw
// Errors are taken in the pattern frame (setpoint - position) and turned into the
// follower's body frame by the relative yaw. Variants:
//   Paper     exactly that;
//   Improved  also predicts the pose over the configured latency (from its capture to
//             the command's effect) and feeds forward the tilt that holds the leader's
//             estimated velocity (follower odometry minus relative velocity) against drag.
#pragma once

#include <stdint.h>

#include <Eigen/Core>

#include "tandem/follower/pid.hpp"
#include "tandem/follower/pose_filter.hpp"

namespace tandem::follower {

enum class ControllerVariant : uint8_t { Paper, Improved };

struct ControllerConfig {
  ControllerVariant variant = ControllerVariant::Paper;
  // Follower body origin in the pattern frame (x towards the leader's back, y right, z up).
  Eigen::Vector3d setpoint_m{1.6, 0.0, 0.0};
  // Defaults = follower/config/follower.yaml (derivation: docs/follower.md, control).
  PidGains lateral{1.10, 0.0, 1.18, 0.2, 1.0};       // roll (fraction per m; per m/s)
  PidGains longitudinal{1.10, 0.0, 1.18, 0.2, 1.0};  // pitch
  PidGains height{2.6, 0.0, 2.9, 0.2, 1.0};          // gaz (fraction of vz_max per m)
  PidGains yaw{1.7, 0.0, 0.05, 0.0, 1.0};            // yaw rate (fraction per rad; per rad/s)
  // Improved variant.
  double latency_ms = 50;          // capture to the command taking effect
  double feed_forward_gain = 1.0;  // 0..1 of the leader-velocity feed-forward
  double max_prediction_ms = 150;  // never extrapolate a pose further than this
  // What the fractions mean on the drone (its configuration), for the feed-forward.
  double euler_angle_max_rad = 0.2094;  // control:euler_angle_max, 12 deg
  double drag_per_s = 0.58;             // horizontal drag of the drone (1 / time constant)
};

// The follower's own motion from its navdata (body frame, m/s); valid = false without one.
struct OwnMotion {
  bool valid = false;
  double vx_m_s = 0, vy_m_s = 0;
};

struct ControlTerms {
  PidTerms roll, pitch, gaz, yaw;
};

struct ControlOutput {
  double roll = 0, pitch = 0, gaz = 0, yaw_rate = 0;          // PCMD fractions, [-1, 1]
  Eigen::Vector3d error_m = Eigen::Vector3d::Zero();          // setpoint - position, pattern frame
  Eigen::Vector3d used_position_m = Eigen::Vector3d::Zero();  // after prediction
  Eigen::Vector3d leader_velocity_m_s = Eigen::Vector3d::Zero();  // Improved: estimate, pattern
  ControlTerms terms;
};

class FollowingController {
 public:
  FollowingController() = default;
  explicit FollowingController(const ControllerConfig& config);

  // One control step at now_us on the filtered pose (captured at pose.capture_us <= now_us).
  const ControlOutput& update(const FilteredPose& pose, const OwnMotion& own, uint64_t now_us);
  // Forget integrals and the previous step's time (after a loss of the pattern).
  void reset();

  const ControlOutput& output() const { return out_; }
  const ControllerConfig& config() const { return config_; }

 private:
  ControllerConfig config_;
  Pid roll_, pitch_, gaz_, yaw_;
  uint64_t last_us_ = 0;
  bool has_last_ = false;
  ControlOutput out_;
};

}  // namespace tandem::follower
