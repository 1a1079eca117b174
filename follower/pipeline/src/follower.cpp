#include "tandem/follower/follower.hpp"

#include <algorithm>

namespace tandem::follower {

msg::Command make_command(msg::CommandMode mode, double roll, double pitch, double gaz,
                          double yaw_rate) {
  msg::Command c;
  c.mode = mode;
  c.roll = CmdFraction::from_double(std::clamp(roll, -1.0, 1.0));  // saturates at 1 - 2^-15
  c.pitch = CmdFraction::from_double(std::clamp(pitch, -1.0, 1.0));
  c.gaz = CmdFraction::from_double(std::clamp(gaz, -1.0, 1.0));
  c.yaw_rate = CmdFraction::from_double(std::clamp(yaw_rate, -1.0, 1.0));
  return c;
}

Follower::Follower(const FollowerConfig& config)
    : config_(config),
      pipeline_(config.pipeline),
      filter_(config.filter),
      controller_(config.controller),
      supervisor_(config.supervisor) {}

PoseMeasurement measurement_of(const FramePipelineResult& r) {
  PoseMeasurement m;
  m.status = r.status;
  m.markers = r.detection.count;
  m.capture_us = r.capture_us;
  m.follower_in_pattern_m = r.follower_in_pattern_m;
  m.relative_yaw_rad = r.relative_yaw_rad;
  m.bearing_rad = r.bearing_rad;
  return m;
}

const FrameRecord& Follower::on_frame(const vision::ImageView& frame, uint64_t capture_us,
                                      uint64_t now_us) {
  return on_measurement(
      measurement_of(pipeline_.process(frame, capture_us, imu_gravity_camera(capture_us))), now_us);
}

std::optional<Eigen::Vector3d> Follower::imu_gravity_camera(uint64_t capture_us) const {
  if (!gravity_cam_) return std::nullopt;
  const uint64_t age_us =
      capture_us > gravity_us_ ? capture_us - gravity_us_ : gravity_us_ - capture_us;
  if (double(age_us) > config_.pipeline.max_imu_age_ms * 1e3) return std::nullopt;
  return gravity_cam_;
}

const FrameRecord& Follower::on_measurement(const PoseMeasurement& m, uint64_t now_us) {
  FrameRecord& rec = record_;
  rec.capture_us = m.capture_us;
  rec.processed_us = now_us;
  rec.status = m.status;
  rec.markers = m.markers;
  rec.pose_valid = m.status == FrameStatus::Ok;
  if (rec.pose_valid) {
    rec.raw_position_m = m.follower_in_pattern_m;
    rec.raw_yaw_rad = m.relative_yaw_rad;
    rec.raw_bearing_rad = m.bearing_rad;
    filter_.update(m.follower_in_pattern_m, m.relative_yaw_rad, m.bearing_rad, m.capture_us);
    supervisor_.on_good_pose(m.capture_us, now_us);
  } else {
    supervisor_.tick(now_us);
  }
  if (rec.pose_valid && supervisor_.state() == FollowerState::Follow) {
    control_step(now_us);
  } else if (supervisor_.state() != FollowerState::Follow) {
    controller_.reset();  // integrals start from zero when following resumes
    has_control_ = false;
  }
  fill_record(now_us);
  return rec;
}

void Follower::fill_record(uint64_t now_us) {
  FrameRecord& rec = record_;
  const FilteredPose& f = filter_.state();
  rec.filtered_position_m = f.position_m;
  rec.filtered_velocity_m_s = f.velocity_m_s;
  rec.filtered_yaw_rad = f.yaw_rad;
  rec.filtered_bearing_rad = f.bearing_rad;
  rec.setpoint_m = config_.controller.setpoint_m;
  rec.error_m = controller_.output().error_m;
  rec.terms = controller_.output().terms;
  // A preview: the one-shots (FlatTrim) belong to the caller's command(), which sends.
  const std::optional<msg::Command> cmd = next_command(now_us);
  rec.command_sent = cmd.has_value();
  rec.command = cmd.value_or(msg::Command{});
  rec.state = supervisor_.state();
  rec.reason = supervisor_.reason();
  rec.latency_ms = now_us >= rec.capture_us ? double(now_us - rec.capture_us) * 1e-3 : 0.0;
}

void Follower::control_step(uint64_t now_us) {
  controller_.update(filter_.state(), own_, now_us);
  has_control_ = true;
  control_pose_us_ = filter_.state().capture_us;
}

void Follower::on_navstate(const msg::NavState& nav, uint64_t now_us) {
  own_.valid = true;
  own_.vx_m_s = nav.vx_mm_s.to_double() * 1e-3;
  own_.vy_m_s = nav.vy_mm_s.to_double() * 1e-3;
  if (config_.pipeline.use_imu_gravity) {
    gravity_cam_ =
        pose::gravity_in_camera(nav.roll_mrad.to_double() * 1e-3, nav.pitch_mrad.to_double() * 1e-3,
                                config_.pipeline.mount);
    gravity_us_ = now_us;
  }
  supervisor_.on_navstate(nav, now_us);
}

void Follower::on_heartbeat(const msg::Heartbeat& hb, uint64_t now_us) {
  supervisor_.on_heartbeat(hb, now_us);
}

void Follower::on_operator(OperatorCommand cmd, uint64_t now_us) {
  supervisor_.on_operator(cmd, now_us);
}

std::optional<msg::Command> Follower::command(uint64_t now_us) {
  supervisor_.tick(now_us);
  if (supervisor_.directive() == Directive::None) trimmed_for_takeoff_ = false;
  std::optional<msg::Command> c = next_command(now_us);
  if (c && c->mode == msg::CommandMode::FlatTrim) trimmed_for_takeoff_ = true;
  return c;
}

std::optional<msg::Command> Follower::next_command(uint64_t now_us) const {
  switch (supervisor_.directive()) {
    case Directive::None:
      return std::nullopt;
    case Directive::TakeOff:
      // AT*FTRIM levels the drone's attitude reference; it is only valid on the ground, once
      // before each take-off (an untrimmed AR.Drone drifts in hover).
      if (!trimmed_for_takeoff_ && !supervisor_.drone_flying()) {
        return make_command(msg::CommandMode::FlatTrim);
      }
      return make_command(msg::CommandMode::TakeOff);
    case Directive::Land:
      return make_command(msg::CommandMode::Land);
    case Directive::Hover:
      return make_command(msg::CommandMode::Hover);
    case Directive::Follow:
      break;
  }
  // Never a command from a pose older than max_pose_age_ms: hover instead.
  if (!has_control_ || !supervisor_.pose_fresh(control_pose_us_, now_us)) {
    return make_command(msg::CommandMode::Hover);
  }
  const ControlOutput& u = controller_.output();
  return make_command(msg::CommandMode::Move, u.roll, u.pitch, u.gaz, u.yaw_rate);
}

}  // namespace tandem::follower
