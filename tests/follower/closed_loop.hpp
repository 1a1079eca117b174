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

inline LoopResult run_closed_loop(const LoopOptions& o) {
  LoopResult out;
  sim::DroneModel model(o.drone, o.seed);
  model.flat_trim();  // as before every flight
  follower::Follower f(o.config);
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  struct Pending {
    uint64_t due_us;
    follower::PoseMeasurement m;
  };
  std::deque<Pending> poses;
  std::deque<std::pair<uint64_t, msg::Command>> commands;
  const double frame_us = 1e6 / o.frame_rate_hz;
  double next_frame_us = 0;
  const uint64_t processing_us = uint64_t(o.processing_ms * 1e3);
  const uint64_t transport_us = uint64_t(o.transport_ms * 1e3);
  bool leader_shown = false;
  uint64_t shown_us = 0, airborne_us = 0, end_us = ~uint64_t(0);
  LeaderPose leader0;
  msg::Command applied;
  uint32_t seq = 0;
  auto send = [&](uint64_t now) {
    if (const auto c = f.command(now)) commands.emplace_back(now + transport_us, *c);
  };
  f.on_operator(follower::OperatorCommand::Start, 0);
  for (uint64_t now = 0; now < end_us && now < uint64_t(60e6); now += 1000) {
    model.step(1e-3);
    const sim::TrueState& truth = model.truth();
    while (!commands.empty() && commands.front().first <= now) {
      detail::apply(commands.front().second, &model);
      applied = commands.front().second;
      commands.pop_front();
    }
    if (now % 5000 == 0) {  // navdata at 200 Hz
      const sim::DroneTelemetry tel = model.telemetry();
      msg::NavState nav;
      if (ardrone::to_navstate(tel.state_bits, ++seq, tel.demo, uint32_t(tel.drone_time_us), false,
                               &nav)) {
        f.on_navstate(nav, now);
      }
    }
    if (!leader_shown && truth.phase == sim::FlightPhase::Flying) {
      if (airborne_us == 0) airborne_us = now;
      if (double(now - airborne_us) * 1e-6 >= o.hover_before_s) {
        const Eigen::Vector3d start = o.config.controller.setpoint_m +
                                      Eigen::Vector3d(o.offset_x_m, o.offset_y_m, o.offset_z_m);
        leader0 = detail::leader_for(truth, start, truth.yaw_rad);
        leader_shown = true;
        shown_us = now;
        end_us = now + uint64_t(o.follow_s * 1e6);
      }
    }
    LeaderPose leader = leader0;
    const double t_s = leader_shown ? double(now - shown_us) * 1e-6 : 0.0;
    if (leader_shown && o.leader_motion) {
      const LeaderPose d = o.leader_motion(t_s);
      leader.x_m += d.x_m;
      leader.y_m += d.y_m;
      leader.height_m += d.height_m;
      leader.yaw_rad += d.yaw_rad;
    }
    if (double(now) >= next_frame_us) {  // a frame is captured (1 ms resolution)
      next_frame_us += frame_us;
      follower::PoseMeasurement m;
      m.capture_us = now;
      if (leader_shown && o.visible(t_s)) {
        m.status = follower::FrameStatus::Ok;
        m.markers = 3;
        m.follower_in_pattern_m =
            detail::in_pattern(truth, leader) + Eigen::Vector3d(o.sigma_depth_m * n01(rng),
                                                                o.sigma_lateral_m * n01(rng),
                                                                o.sigma_lateral_m * n01(rng));
        m.relative_yaw_rad =
            std::remainder(truth.yaw_rad - leader.yaw_rad, 2 * M_PI) + o.sigma_yaw_rad * n01(rng);
        m.bearing_rad = detail::bearing_of(truth, leader) + o.sigma_bearing_rad * n01(rng);
      }
      poses.push_back({now + processing_us, m});
    }
    bool sent = false;
    while (!poses.empty() && poses.front().due_us <= now) {
      f.on_measurement(poses.front().m, now);
      poses.pop_front();
      send(now);
      sent = true;
    }
    if (!sent && now % 20000 == 0) send(now);  // >= 50 Hz between frames
    if (f.state() == follower::FollowerState::Follow) out.followed = true;
    if (leader_shown && now % 10000 == 0) {
      out.samples.push_back({t_s, detail::in_pattern(truth, leader),
                             detail::bearing_of(truth, leader), f.state(), applied});
    }
  }
  out.final_truth = model.truth();
  return out;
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
