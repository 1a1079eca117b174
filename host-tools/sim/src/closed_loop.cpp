#include "tandem/sim/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "tandem/render/renderer.hpp"
#include "tandem/sim/camera_view.hpp"
#include "tandem/sim/vehicles.hpp"

namespace tandem::sim {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

uint64_t us(double ms) {
  return static_cast<uint64_t>(std::llround(ms * 1000));
}

// A captured frame on its way to the follower (readout + processing latency).
struct Capture {
  uint64_t capture_us = 0;
  std::vector<uint8_t> pixels;
  detail::ViewTruth truth;
  detail::Kinematics leader, follower;
  bool region = false;
  render::Scene scene;  // to re-render in full if the detector looked outside the region
};

SimOptions prepare(SimOptions o) {
  o.follower.controller.variant = o.scenario.controller == "improved"
                                      ? follower::ControllerVariant::Improved
                                      : follower::ControllerVariant::Paper;
  return o;
}

}  // namespace

struct Simulation::Impl {
  SimOptions o;
  const Scenario& s;
  follower::Follower follower;
  std::optional<follower::Follower> saved;  // before a region frame, to redo it in full
  detail::Leader leader;
  std::optional<detail::FollowerPlant> plant;
  detail::Gusts gusts;
  render::Renderer renderer;
  std::vector<render::ClutterObject> clutter;
  DelayLine<Capture> frames;
  std::optional<detail::Kinematics> leader_k, follower_k;
  RunResult r;
  uint64_t window_open_us = 0;
  bool window_open = false;
  ErrorAccumulator paper_acc, truth_acc;
  uint64_t frame_index = 0;

  explicit Impl(const SimOptions& opt)
      : o(prepare(opt)),
        s(o.scenario),
        follower(o.follower),
        leader(s, o.leader_elf, s.seed),
        gusts(s.gust_sd_m_s, s.gust_tau_s, s.seed),
        frames(us(s.readout_ms + s.processing_ms)) {
    // The follower starts on the ground at the setpoint plus the offset, behind the
    // leader's start (pattern frame at the leader's start pose).
    const detail::Kinematics l0 = detail::kinematics(leader.truth(), nullptr, 0);
    const Eigen::Isometry3d wp =
        detail::world_ned_from_body(l0) * o.follower.pipeline.pattern.leader_from_pattern;
    const Eigen::Vector3d sp = o.follower.controller.setpoint_m;
    const Eigen::Vector3d start_p =
        wp * (sp + Eigen::Vector3d(s.start_offset_x_m, s.start_offset_y_m, 0));
    const double yaw0 = l0.yaw_rad + s.start_yaw_deg * M_PI / 180;
    plant.emplace(s, s.seed + 1000, Eigen::Vector3d(start_p.x(), start_p.y(), 0), yaw0);
  }

  detail::Kinematics true_follower() const {
    return detail::kinematics(plant->truth_world(), nullptr, 0);
  }

  void capture(uint64_t t_us) {
    Capture c;
    c.capture_us = t_us;
    c.leader = *leader_k;
    c.follower = *follower_k;
    c.scene = detail::camera_scene(s, o.follower.pipeline, c.leader, c.follower, clutter,
                                   s.seed * 1000003ull + frame_index++);
    if (clutter.empty() && s.clutter > 0 && frame_index == 1) {
      render::Scene placing = c.scene;
      placing.clutter.count = s.clutter;
      clutter = render::random_clutter(placing);
      c.scene.extra_clutter = clutter;
    }
    c.truth = detail::view_truth(c.scene);
    // While the detector tracks, only the pixels it can read are drawn.
    const vision::Detection& prev = follower.pipeline().result().detection;
    if (s.render_region && prev.count == 3) {
      const Eigen::Vector4i reg =
          detail::detector_region(c.scene, prev, o.follower.pipeline.detector);
      if (reg[0] <= reg[2] && reg[1] <= reg[3]) {
        c.scene.region_px = reg;
        c.region = true;
        ++r.region_frames;
        r.region_pixels += double(reg[2] - reg[0] + 1) * double(reg[3] - reg[1] + 1);
      }
    }
    c.pixels.resize(render::Renderer::frame_bytes(c.scene));
    renderer.render(c.scene, c.pixels.data(), c.pixels.size());
    frames.push(t_us, std::move(c));
  }

  // Whether the detector may have read outside the drawn region: then the frame is drawn
  // in full and processed again from the follower's state before it.
  static bool outside(const vision::Detection& d, const Eigen::Vector4i& reg) {
    if (d.full_scan) return true;
    for (int i = 0; i < std::min(d.count, 3); ++i) {
      const auto& m = d.markers[size_t(i)];
      if (m.x0_px - 8 < reg[0] || m.y0_px - 8 < reg[1] || m.x1_px + 8 > reg[2] ||
          m.y1_px + 8 > reg[3])
        return true;
    }
    return false;
  }

  void deliver(Capture& c, uint64_t now_us) {
    const auto& k = o.follower.pipeline.camera.intrinsics();
    const vision::ImageView view{c.pixels.data(), k.width, k.height, k.width,
                                 vision::PixelFormat::BayerRggb};
    const double imu_error_deg = imu_gravity_error_deg(c);
    auto t0 = Clock::now();
    if (c.region) saved = follower;
    const follower::FrameRecord* rec = &follower.on_frame(view, c.capture_us, now_us);
    if (c.region && outside(follower.pipeline().result().detection, *c.scene.region_px)) {
      follower = *saved;
      r.profile.follower_s += since(t0);
      t0 = Clock::now();
      c.scene.region_px.reset();
      c.region = false;
      renderer.render(c.scene, c.pixels.data(), c.pixels.size());
      ++r.region_redone;
      r.profile.render_s += since(t0);
      t0 = Clock::now();
      rec = &follower.on_frame(view, c.capture_us, now_us);
    }
    const std::optional<msg::Command> cmd = follower.command(now_us);
    r.profile.follower_s += since(t0);
    if (cmd) plant->send(*cmd, now_us);
    follower::append_csv_row(*rec, &r.follower_csv);
    record(c, *rec, cmd);
    r.rows.back().imu_gravity_error_deg = imu_error_deg;
  }

  // What the follower's NavState-derived gravity gets wrong for this capture (its delay,
  // the fixed-point attitude, and any sign slip between model, navdata, proxy and pose).
  double imu_gravity_error_deg(const Capture& c) const {
    const std::optional<Eigen::Vector3d> g = follower.imu_gravity_camera(c.capture_us);
    if (!g) return -1;
    const Eigen::Vector3d truth = render::down_in_camera(c.scene);
    const double cos_angle = std::clamp(g->normalized().dot(truth), -1.0, 1.0);
    return std::acos(cos_angle) * 180.0 / M_PI;
  }

  void record(const Capture& c, const follower::FrameRecord& rec,
              const std::optional<msg::Command>& cmd) {
    LogRow row;
    row.t_s = c.capture_us / 1e6;
    row.status = rec.status;
    row.state = rec.state;
    row.pose_valid = rec.pose_valid;
    row.est_m = rec.raw_position_m;
    row.est_yaw_rad = rec.raw_yaw_rad;
    row.filtered_m = rec.filtered_position_m;
    row.true_m = c.truth.follower_in_pattern_m;
    row.true_yaw_rad = c.truth.relative_yaw_rad;
    row.setpoint_m = o.follower.controller.setpoint_m;
    if (cmd) {
      row.cmd_roll = cmd->roll.to_double();
      row.cmd_pitch = cmd->pitch.to_double();
      row.cmd_gaz = cmd->gaz.to_double();
      row.cmd_yaw = cmd->yaw_rate.to_double();
    }
    row.leader_x_m = c.leader.position_m.x();
    row.leader_y_m = c.leader.position_m.y();
    row.leader_alt_m = c.leader.position_m.z();
    row.leader_yaw_rad = c.leader.yaw_rad;
    row.follower_x_m = c.follower.position_m.x();
    row.follower_y_m = c.follower.position_m.y();
    row.follower_alt_m = c.follower.position_m.z();
    row.follower_yaw_rad = c.follower.yaw_rad;
    double ox = 0, oy = 0, oyaw = 0, spx = 0, spy = 0;
    if (leader.odometry(&ox, &oy, &oyaw, &spx, &spy)) {
      row.leader_odo_x_m = ox;
      row.leader_odo_y_m = oy;
      row.leader_sp_x_m = spx;
      row.leader_sp_y_m = spy;
      // The follower where the leader's odometry and the vision estimate put it: pattern
      // frame x points to the leader's back.
      if (rec.pose_valid) {
        const double cy = std::cos(oyaw), sy = std::sin(oyaw);
        const double bx = -rec.raw_position_m.x(), by = rec.raw_position_m.y();
        row.follower_est_x_m = ox + cy * bx - sy * by;
        row.follower_est_y_m = oy + sy * bx + cy * by;
      }
    }
    row.region = c.region;
    ++r.frames;
    if (rec.pose_valid) ++r.frames_ok;
    if (rec.state == follower::FollowerState::Follow) r.follower_followed = true;
    update_window(c.capture_us, rec.state);
    row.in_window = window_open && c.capture_us >= window_open_us + us(s.metrics_skip_s * 1000) &&
                    leader.flying_figure();
    if (row.in_window) count(row);
    r.rows.push_back(row);
  }

  void update_window(uint64_t t_us, follower::FollowerState st) {
    const bool following =
        st == follower::FollowerState::Follow || st == follower::FollowerState::Lost;
    if (!window_open && following && leader.flying_figure()) {
      window_open = true;
      window_open_us = t_us;
    }
  }

  void count(const LogRow& row) {
    ++r.frames_in_window;
    const Eigen::Vector3d truth_err = row.true_m - row.setpoint_m;
    r.max_true_distance_error_m = std::max(r.max_true_distance_error_m, truth_err.norm());
    if (s.table == PaperTable::PoseI) {
      if (!row.pose_valid) return;
      ++r.frames_ok_in_window;
      const Eigen::Vector3d e = row.est_m - row.true_m;
      paper_acc.add(e.x(), e.y(), e.z());
      truth_acc.add(e.x(), e.y(), e.z());
      return;
    }
    truth_acc.add(truth_err.x(), truth_err.y(), truth_err.z());
    if (!row.pose_valid) return;
    ++r.frames_ok_in_window;
    const Eigen::Vector3d e = row.est_m - row.setpoint_m;
    paper_acc.add(e.x(), e.y(), e.z());
  }

  void step_vehicles(uint64_t t_us, double dt_s) {
    gusts.step(dt_s);
    auto t0 = Clock::now();
    leader.advance(dt_s, gusts.x(), gusts.y());
    r.profile.leader_s += since(t0);
    t0 = Clock::now();
    plant->advance(t_us, gusts.x(), gusts.y());
    for (const auto& n : plant->navs)
      follower.on_navstate(n, t_us);
    for (const auto& h : plant->heartbeats)
      follower.on_heartbeat(h, t_us);
    plant->navs.clear();
    plant->heartbeats.clear();
    r.profile.plant_s += since(t0);
    const detail::Kinematics lk =
        detail::kinematics(leader.truth(), leader_k ? &*leader_k : nullptr, dt_s);
    const detail::Kinematics fk =
        detail::kinematics(plant->truth_world(), follower_k ? &*follower_k : nullptr, dt_s);
    leader_k = lk;
    follower_k = fk;
  }

  RunResult run(const std::function<void(double, double)>& progress) {
    r.scenario = s;
    const uint64_t end_us = us(s.duration_s * 1000), start_us = us(s.follower_start_s * 1000);
    const uint64_t period_us = static_cast<uint64_t>(std::llround(1e6 / s.frame_rate_hz));
    uint64_t t = 0, next_capture = period_us, next_cmd = 20000, next_progress = 1000000;
    bool started = false;
    step_vehicles(0, 0);
    while (t < end_us) {
      const uint64_t step = std::min<uint64_t>({1000, next_capture - t, end_us - t});
      t += std::max<uint64_t>(step, 1);
      step_vehicles(t, static_cast<double>(step) / 1e6);
      if (!started && t >= start_us) {
        follower.on_operator(follower::OperatorCommand::Start, t);
        started = true;
      }
      if (t >= next_capture) {
        const auto t0 = Clock::now();
        capture(t);
        r.profile.render_s += since(t0);
        next_capture += period_us;
      }
      Capture c;
      while (frames.pop(t, &c))
        deliver(c, t);
      if (t >= next_cmd) {
        const auto t0 = Clock::now();
        if (const auto cmd = follower.command(t)) plant->send(*cmd, t);
        r.profile.follower_s += since(t0);
        next_cmd += 20000;
      }
      if (progress && t >= next_progress) {
        progress(t / 1e6, s.duration_s);
        next_progress += 1000000;
      }
    }
    r.simulated_s = t / 1e6;
    r.leader_done = leader.done();
    r.paper = paper_acc.table();
    r.truth = truth_acc.table();
    if (leader.rig() && leader.rig()->frame)
      r.leader = leader_tracking(leader_fil::tracking_samples(*leader.rig()));
    return std::move(r);
  }
};

Simulation::Simulation(const SimOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Simulation::~Simulation() = default;

RunResult Simulation::run(const std::function<void(double, double)>& progress) {
  return impl_->run(progress);
}

}  // namespace tandem::sim
