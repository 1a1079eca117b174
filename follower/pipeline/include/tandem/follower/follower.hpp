// The follower's pure core (docs/follower.md): FramePipeline + PoseFilter +
// FollowingController + Supervisor -> msg::Command. The runtime feeds it frames,
// NavState, Heartbeats and operator commands with their times (us, one monotonic clock)
// and sends command(now) after every frame and at >= 50 Hz between frames. No I/O, no
// clocks, no heap allocation per frame after construction.
#pragma once

#include <stdint.h>

#include <Eigen/Core>
#include <optional>
#include <string>

#include "tandem/follower/controller.hpp"
#include "tandem/follower/follower_config.hpp"
#include "tandem/follower/frame_pipeline.hpp"
#include "tandem/follower/pose_filter.hpp"
#include "tandem/follower/supervisor.hpp"
#include "tandem/messages.hpp"

namespace tandem::follower {

// One per frame; also exactly one row of the follower's CSV log (csv_header()).
struct FrameRecord {
  uint64_t capture_us = 0, processed_us = 0;
  FrameStatus status = FrameStatus::NoMarkers;
  int markers = 0;
  bool pose_valid = false;
  Eigen::Vector3d raw_position_m = Eigen::Vector3d::Zero();  // pattern frame
  double raw_yaw_rad = 0, raw_bearing_rad = 0;
  Eigen::Vector3d filtered_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d filtered_velocity_m_s = Eigen::Vector3d::Zero();
  double filtered_yaw_rad = 0, filtered_bearing_rad = 0;
  Eigen::Vector3d setpoint_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d error_m = Eigen::Vector3d::Zero();
  ControlTerms terms;
  bool command_sent = false;  // command is what command(processed_us) returns next
  msg::Command command;
  FollowerState state = FollowerState::Idle;
  StateReason reason = StateReason::None;
  double latency_ms = 0;  // capture to command (processed_us - capture_us)
};

// One frame's outcome as the filter and supervisor see it: what FramePipeline produces
// from a frame, or what a vision-free simulation produces from the truth.
struct PoseMeasurement {
  FrameStatus status = FrameStatus::NoMarkers;
  int markers = 0;
  uint64_t capture_us = 0;
  Eigen::Vector3d follower_in_pattern_m = Eigen::Vector3d::Zero();  // valid when Ok
  double relative_yaw_rad = 0, bearing_rad = 0;
};
PoseMeasurement measurement_of(const FramePipelineResult& result);

std::string csv_header();
// Appends one line (with '\n'). Reserve `out` once: appending does not allocate then.
void append_csv_row(const FrameRecord& record, std::string* out);

class Follower {
 public:
  explicit Follower(const FollowerConfig& config);

  // A frame captured at capture_us, processed at now_us (the runtime's clock).
  const FrameRecord& on_frame(const vision::ImageView& frame, uint64_t capture_us, uint64_t now_us);
  // The same without vision: the measurement goes straight to the filter and supervisor.
  const FrameRecord& on_measurement(const PoseMeasurement& m, uint64_t now_us);
  void on_navstate(const msg::NavState& nav, uint64_t now_us);
  void on_heartbeat(const msg::Heartbeat& hb, uint64_t now_us);
  void on_operator(OperatorCommand cmd, uint64_t now_us);
  void finish_after_landing() { supervisor_.finish_after_landing(); }  // Supervisor's

  // The Command to send now; empty while Idle or Landed.
  std::optional<msg::Command> command(uint64_t now_us);

  FollowerState state() const { return supervisor_.state(); }
  bool finished() const { return supervisor_.finished(); }
  const Supervisor& supervisor() const { return supervisor_; }
  const FramePipeline& pipeline() const { return pipeline_; }
  const PoseFilter& filter() const { return filter_; }
  const FollowingController& controller() const { return controller_; }
  const FollowerConfig& config() const { return config_; }
  // Gravity in the camera from the last NavState, when use_imu_gravity and that NavState
  // arrived within max_imu_age_ms of capture_us (before or after it); else empty.
  std::optional<Eigen::Vector3d> imu_gravity_camera(uint64_t capture_us) const;

 private:
  void control_step(uint64_t now_us);
  void fill_record(uint64_t now_us);
  // What command(now_us) returns, without its side effects (for the frame record).
  std::optional<msg::Command> next_command(uint64_t now_us) const;

  FollowerConfig config_;
  FramePipeline pipeline_;
  PoseFilter filter_;
  FollowingController controller_;
  Supervisor supervisor_;
  OwnMotion own_;
  std::optional<Eigen::Vector3d> gravity_cam_;  // down, camera frame, from NavState
  uint64_t gravity_us_ = 0;                     // when that NavState arrived
  bool trimmed_for_takeoff_ = false;            // FlatTrim sent for the take-off in progress
  bool has_control_ = false;  // controller_.output() holds a command for control_pose_us_
  uint64_t control_pose_us_ = 0;
  FrameRecord record_;
};

msg::Command make_command(msg::CommandMode mode, double roll = 0, double pitch = 0, double gaz = 0,
                          double yaw_rate = 0);

}  // namespace tandem::follower
