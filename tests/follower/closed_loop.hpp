// A vision-free closed loop around the one AR.Drone model (host-tools/drone-model): the
// model's truth -> the follower's relative pose (pattern frame) with noise, at the frame
// rate, delivered after a processing delay -> Follower (filter, controller, supervisor)
// -> Command, applied to the model after a transport delay (serial, proxy, the drone's
// own loop); NavState from the model's telemetry at 200 Hz. Simulated time, fixed seed.
// Used by the closed-loop tests and by follower_step_response (docs/follower.md).
#pragma once

#include <cmath>
#include <deque>
#include <functional>
#include <random>
#include <vector>

#include "tandem/ardrone/navstate_conversion.hpp"
#include "tandem/follower/follower.hpp"
#include "tandem/sim/drone_model.hpp"

namespace tandem::follower_test {

struct LeaderPose {
  double x_m = 0, y_m = 0, height_m = 0, yaw_rad = 0;  // pattern origin, world frame
};

struct LoopOptions {
  follower::FollowerConfig config;
  sim::DroneModelConfig drone;
  uint64_t seed = 1;
  double frame_rate_hz = 60;
  double processing_ms = 20;  // capture -> Follower (exposure, readout, pipeline)
  double transport_ms = 30;   // Command -> the model (serial, proxy, UDP, drone loop)
  double sigma_depth_m = 0.02, sigma_lateral_m = 0.005;  // pose noise (docs/pose.md scale)
  double sigma_yaw_rad = 0.015, sigma_bearing_rad = 0.003;
  // The follower starts this far from its setpoint (pattern frame) when the leader is
  // first seen, at rest after take-off and a hover: a step of the setpoint.
  double offset_x_m = 0, offset_y_m = 0, offset_z_m = 0;
  double hover_before_s = 1.0;  // hover between take-off and the leader appearing
  double follow_s = 8.0;        // run this long after the leader appears
  // Leader motion relative to where it first appears (s -> pose offset), optional.
  std::function<LeaderPose(double)> leader_motion;
  // Frames with a pose (the rest are NoMarkers), from the leader's appearance (s).
  std::function<bool(double)> visible = [](double) { return true; };
};

struct LoopSample {
  double t_s;                  // since the leader appeared
  Eigen::Vector3d position_m;  // true follower position in the pattern frame
  double bearing_rad;          // true pattern bearing
  follower::FollowerState state;
  msg::Command command;  // last applied to the model
};

struct LoopResult {
  std::vector<LoopSample> samples;  // every 10 ms
  bool followed = false;            // reached Follow
  sim::TrueState final_truth;
};

namespace detail {

inline Eigen::Vector3d in_pattern(const sim::TrueState& f, const LeaderPose& l) {
  const double dx = f.x_m - l.x_m, dy = f.y_m - l.y_m;
  const double c = std::cos(l.yaw_rad), s = std::sin(l.yaw_rad);
  // Pattern x = the leader's back, y = its right, z = up.
  return {-(c * dx + s * dy), -s * dx + c * dy, f.altitude_m - l.height_m};
}

inline double bearing_of(const sim::TrueState& f, const LeaderPose& l) {
  const double dx = l.x_m - f.x_m, dy = l.y_m - f.y_m;
  const double c = std::cos(f.yaw_rad), s = std::sin(f.yaw_rad);
  return std::atan2(-s * dx + c * dy, c * dx + s * dy);
}

// The leader that makes `f` sit at `p` (pattern frame) with the leader heading `yaw`.
inline LeaderPose leader_for(const sim::TrueState& f, const Eigen::Vector3d& p, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  // f - l = -p.x * forward + p.y * right.
  const double dx = -p.x() * c - p.y() * s, dy = -p.x() * s + p.y() * c;
  return {f.x_m - dx, f.y_m - dy, f.altitude_m - p.z(), yaw};
}

inline void apply(const msg::Command& c, sim::DroneModel* m) {
  switch (c.mode) {
    case msg::CommandMode::TakeOff:
      m->set_ref(true, false);
      break;
    case msg::CommandMode::FlatTrim:
      m->flat_trim();
      break;
    case msg::CommandMode::Land:
      m->set_ref(false, false);
      break;
    case msg::CommandMode::Hover:
      m->set_pcmd(false, 0, 0, 0, 0);
      break;
    case msg::CommandMode::Move:
      m->set_pcmd(true, c.roll.to_double(), c.pitch.to_double(), c.gaz.to_double(),
                  c.yaw_rate.to_double());
      break;
    default:
      break;
  }
}

}  // namespace detail

// The loop's state; run() steps it in 1 ms ticks of simulated time.
class ClosedLoop {
 public:
  explicit ClosedLoop(const LoopOptions& o)
      : o_(o), model_(o.drone, o.seed), f_(o.config), rng_(o.seed) {
    model_.flat_trim();  // as before every flight
  }

  LoopResult run() {
    f_.on_operator(follower::OperatorCommand::Start, 0);
    for (uint64_t now = 0; now < end_us_ && now < uint64_t(60e6); now += 1000) {
      model_.step(1e-3);
      apply_due_commands(now);
      if (now % 5000 == 0) send_navstate(now);  // navdata at 200 Hz
      maybe_show_leader(now);
      const LeaderPose leader = leader_at(now);
      if (double(now) >= next_frame_us_) capture(now, leader);  // 1 ms resolution
      deliver(now);
      if (f_.state() == follower::FollowerState::Follow) out_.followed = true;
      if (shown_ && now % 10000 == 0) {
        const sim::TrueState& t = model_.truth();
        out_.samples.push_back({seconds_since_shown(now), detail::in_pattern(t, leader),
                                detail::bearing_of(t, leader), f_.state(), applied_});
      }
    }
    out_.final_truth = model_.truth();
    return out_;
  }

 private:
  struct Pending {
    uint64_t due_us;
    follower::PoseMeasurement m;
  };

  double seconds_since_shown(uint64_t now) const {
    return shown_ ? double(now - shown_us_) * 1e-6 : 0.0;
  }

  void apply_due_commands(uint64_t now) {
    while (!commands_.empty() && commands_.front().first <= now) {
      detail::apply(commands_.front().second, &model_);
      applied_ = commands_.front().second;
      commands_.pop_front();
    }
  }

  void send_navstate(uint64_t now) {
    const sim::DroneTelemetry tel = model_.telemetry();
    msg::NavState nav;
    if (ardrone::to_navstate(tel.state_bits, ++seq_, tel.demo, uint32_t(tel.drone_time_us), false,
                             &nav)) {
      f_.on_navstate(nav, now);
    }
  }

  // The leader appears hover_before_s after the take-off ends, offset from the setpoint.
  void maybe_show_leader(uint64_t now) {
    const sim::TrueState& t = model_.truth();
    if (shown_ || t.phase != sim::FlightPhase::Flying) return;
    if (airborne_us_ == 0) airborne_us_ = now;
    if (double(now - airborne_us_) * 1e-6 < o_.hover_before_s) return;
    const Eigen::Vector3d start = o_.config.controller.setpoint_m +
                                  Eigen::Vector3d(o_.offset_x_m, o_.offset_y_m, o_.offset_z_m);
    leader0_ = detail::leader_for(t, start, t.yaw_rad);
    shown_ = true;
    shown_us_ = now;
    end_us_ = now + uint64_t(o_.follow_s * 1e6);
  }

  LeaderPose leader_at(uint64_t now) const {
    LeaderPose l = leader0_;
    if (!shown_ || !o_.leader_motion) return l;
    const LeaderPose d = o_.leader_motion(seconds_since_shown(now));
    l.x_m += d.x_m;
    l.y_m += d.y_m;
    l.height_m += d.height_m;
    l.yaw_rad += d.yaw_rad;
    return l;
  }

  // A frame: the true relative pose plus noise, delivered after the processing delay.
  void capture(uint64_t now, const LeaderPose& leader) {
    next_frame_us_ += 1e6 / o_.frame_rate_hz;
    const sim::TrueState& t = model_.truth();
    follower::PoseMeasurement m;
    m.capture_us = now;
    if (shown_ && o_.visible(seconds_since_shown(now))) {
      m.status = follower::FrameStatus::Ok;
      m.markers = 3;
      m.follower_in_pattern_m =
          detail::in_pattern(t, leader) + Eigen::Vector3d(o_.sigma_depth_m * n01_(rng_),
                                                          o_.sigma_lateral_m * n01_(rng_),
                                                          o_.sigma_lateral_m * n01_(rng_));
      m.relative_yaw_rad =
          std::remainder(t.yaw_rad - leader.yaw_rad, 2 * M_PI) + o_.sigma_yaw_rad * n01_(rng_);
      m.bearing_rad = detail::bearing_of(t, leader) + o_.sigma_bearing_rad * n01_(rng_);
    }
    poses_.push_back({now + uint64_t(o_.processing_ms * 1e3), m});
  }

  // Poses reach the Follower; a Command follows each, and one every 20 ms between them.
  void deliver(uint64_t now) {
    bool sent = false;
    while (!poses_.empty() && poses_.front().due_us <= now) {
      f_.on_measurement(poses_.front().m, now);
      poses_.pop_front();
      send(now);
      sent = true;
    }
    if (!sent && now % 20000 == 0) send(now);
  }

  void send(uint64_t now) {
    if (const auto c = f_.command(now)) {
      commands_.emplace_back(now + uint64_t(o_.transport_ms * 1e3), *c);
    }
  }

  const LoopOptions& o_;
  sim::DroneModel model_;
  follower::Follower f_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n01_{0.0, 1.0};
  std::deque<Pending> poses_;
  std::deque<std::pair<uint64_t, msg::Command>> commands_;
  double next_frame_us_ = 0;
  bool shown_ = false;
  uint64_t shown_us_ = 0, airborne_us_ = 0, end_us_ = ~uint64_t(0);
  LeaderPose leader0_;
  msg::Command applied_;
  uint32_t seq_ = 0;
  LoopResult out_;
};

inline LoopResult run_closed_loop(const LoopOptions& o) {
  return ClosedLoop(o).run();
}

// Step-response figures of one axis of the error (position - setpoint), from its start.
struct StepFigures {
  double initial_m = 0;
  double overshoot_frac = 0;  // largest excursion past zero / |initial|
  double rise_s = -1;         // first time |error| <= 10 % of |initial|
  double settling_s = -1;     // last time |error| > band, -1 if it never leaves it
  double final_abs_m = 0;     // mean |error| over the last second
  int zero_crossings = 0;     // sign changes of error beyond +-band/2 (oscillation)
};

inline StepFigures step_figures(const LoopResult& r, int axis, const Eigen::Vector3d& setpoint,
                                double band_m) {
  StepFigures s;
  if (r.samples.empty()) return s;
  auto err = [&](const LoopSample& x) { return x.position_m[axis] - setpoint[axis]; };
  s.initial_m = err(r.samples.front());
  const double sign = s.initial_m >= 0 ? 1 : -1;
  const double end_t = r.samples.back().t_s;
  double final_sum = 0;
  int final_n = 0, last_side = 1;
  for (const LoopSample& x : r.samples) {
    const double e = err(x) * sign;  // positive: on the starting side
    s.overshoot_frac = std::max(s.overshoot_frac, -e / std::fabs(s.initial_m));
    if (s.rise_s < 0 && e <= 0.1 * std::fabs(s.initial_m)) s.rise_s = x.t_s;
    if (std::fabs(e) > band_m) s.settling_s = x.t_s;
    const int side = e > band_m / 2 ? 1 : e < -band_m / 2 ? -1 : 0;
    if (side != 0 && side != last_side) {
      ++s.zero_crossings;
      last_side = side;
    }
    if (x.t_s >= end_t - 1.0) {
      final_sum += std::fabs(e);
      ++final_n;
    }
  }
  s.final_abs_m = final_n ? final_sum / final_n : 0;
  return s;
}

}  // namespace tandem::follower_test
