#include "tandem/sitl/scene.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <mutex>
#include <optional>

#include "tandem/render/renderer.hpp"
#include "tandem/sim/camera_view.hpp"
#include "tandem/sim/sim_frame_writer.hpp"
#include "tandem/sim/truth_wire.hpp"
#include "tandem/sim/vehicles.hpp"
#include "tandem/sitl/child.hpp"

namespace tandem::sitl {

namespace {

constexpr int kRegionExtraPx = 32;  // the detector's tracking windows around last frame's balls

const char* phase_name(sim::FlightPhase p) {
  static const char* const kNames[] = {"landed", "spinning-up", "taking-off",
                                       "flying", "landing",     "emergency"};
  return kNames[int(p)];
}

uint64_t monotonic_us() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return uint64_t(ts.tv_sec) * 1000000u + uint64_t(ts.tv_nsec) / 1000u;
}

void sleep_until_s(double t) {
  timespec ts{};
  ts.tv_sec = time_t(t);
  ts.tv_nsec = long((t - double(ts.tv_sec)) * 1e9);
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// The latest truth of one emulator, and its kinematics (rates from the previous sample).
struct TruthTrack {
  int fd = -1;
  std::optional<sim::TruthSample> last;
  std::optional<sim::detail::Kinematics> kin;
  uint64_t lost = 0;

  void drain(const Eigen::Vector3d& origin, double yaw0) {
    uint8_t buf[256];
    ssize_t n;
    while ((n = ::recv(fd, buf, sizeof buf, MSG_DONTWAIT)) > 0) {
      sim::TruthSample s;
      if (!sim::decode_truth(buf, size_t(n), &s)) continue;
      if (last && s.sequence > last->sequence + 1) lost += s.sequence - last->sequence - 1;
      const double dt = last ? s.t_s - last->t_s : 0;
      const sim::TrueState w = sim::detail::moved_to_world(s.state, origin, yaw0);
      kin = sim::detail::kinematics(w, kin ? &*kin : nullptr, dt);
      last = s;
    }
  }
};

}  // namespace

void follower_start(const sim::Scenario& s, const follower::PipelineConfig& pc,
                    const Eigen::Vector3d& setpoint_m, Eigen::Vector3d* origin_m,
                    double* yaw0_rad) {
  const sim::detail::Kinematics l0 = sim::detail::kinematics(sim::TrueState{}, nullptr, 0);
  const Eigen::Isometry3d wp =
      sim::detail::world_ned_from_body(l0) * pc.pattern.leader_from_pattern;
  const Eigen::Vector3d p =
      wp * (setpoint_m + Eigen::Vector3d(s.start_offset_x_m, s.start_offset_y_m, 0));
  *origin_m = Eigen::Vector3d(p.x(), p.y(), 0);
  *yaw0_rad = l0.yaw_rad + s.start_yaw_deg * M_PI / 180;
}

struct Scene::Impl {
  SceneOptions o;
  Eigen::Vector3d follower_origin = Eigen::Vector3d::Zero();
  double follower_yaw0 = 0;
  TruthTrack leader, follower;
  render::Renderer renderer;
  std::vector<render::ClutterObject> clutter;
  std::vector<uint8_t> pixels;
  std::unique_ptr<sim::SimFrameWriter> writer;
  uint64_t index = 0;
  mutable std::mutex mu;
  SceneSnapshot snap;
  std::vector<SceneRow> rows;

  explicit Impl(SceneOptions opt, const Eigen::Vector3d& setpoint) : o(std::move(opt)) {
    follower_start(o.scenario, o.pipeline, setpoint, &follower_origin, &follower_yaw0);
    leader.fd = o.leader_truth_fd;
    follower.fd = o.follower_truth_fd;
  }
  ~Impl() {
    ::close(leader.fd);
    ::close(follower.fd);
  }

  render::Scene scene_now(double t_run, bool* full) {
    render::Scene sc = sim::detail::camera_scene(o.scenario, o.pipeline, *leader.kin, *follower.kin,
                                                 clutter, o.scenario.seed * 1000003ull + index++);
    if (clutter.empty() && o.scenario.clutter > 0) {  // placed once, as tandem sim does
      render::Scene placing = sc;
      placing.clutter.count = o.scenario.clutter;
      clutter = render::random_clutter(placing);
      sc.extra_clutter = clutter;
    }
    sc.show_pattern = !occluded(o.faults, t_run);
    *full = true;
    if (o.full_frames || !sc.show_pattern) return sc;
    Eigen::Vector4i r = sim::detail::detector_region(sc, vision::Detection{}, o.pipeline.detector);
    if (r[0] > r[2]) return sc;  // a ball out of view: the whole frame
    const auto& k = o.pipeline.camera.intrinsics();
    r[0] = std::max(0, r[0] - kRegionExtraPx);
    r[1] = std::max(0, r[1] - kRegionExtraPx);
    r[2] = std::min(k.width - 1, r[2] + kRegionExtraPx);
    r[3] = std::min(k.height - 1, r[3] + kRegionExtraPx);
    sc.region_px = r;
    *full = false;
    return sc;
  }

  // One camera period: false once the follower has gone.
  bool frame(double t_run) {
    leader.drain(Eigen::Vector3d::Zero(), 0);
    follower.drain(follower_origin, follower_yaw0);
    if (!leader.kin || !follower.kin) return true;
    const uint64_t capture_us = monotonic_us();
    const double r0 = monotonic_s();
    bool full = true;
    const render::Scene sc = scene_now(t_run, &full);
    pixels.resize(render::Renderer::frame_bytes(sc));
    renderer.render(sc, pixels.data(), pixels.size());
    const auto& k = o.pipeline.camera.intrinsics();
    const vision::ImageView view{pixels.data(), k.width, k.height, k.width,
                                 vision::PixelFormat::BayerRggb};
    const double render_ms = (monotonic_s() - r0) * 1000;
    const bool ok = writer->write(view, capture_us);
    SceneRow row;
    row.capture_us = capture_us;
    row.t_s = t_run;
    row.true_m = sim::detail::view_truth(sc).follower_in_pattern_m;
    row.leader_flying_figure = o.leader_flying_figure && o.leader_flying_figure();
    row.occluded = !sc.show_pattern;
    row.full_frame = full;
    std::lock_guard<std::mutex> lock(mu);
    rows.push_back(row);
    snap.frames += ok ? 1 : 0;
    snap.full_frames += full ? 1 : 0;
    snap.render_ms_max = std::max(snap.render_ms_max, render_ms);
    snap.render_ms_sum += render_ms;
    snap.truth_lost = leader.lost + follower.lost;
    snap.leader_phase = phase_name(leader.last->state.phase);
    snap.follower_phase = phase_name(follower.last->state.phase);
    snap.leader_alt_m = leader.last->state.altitude_m;
    snap.follower_alt_m = follower.last->state.altitude_m;
    if (!ok) snap.error = "the follower closed its camera socket";
    return ok;
  }

  uint64_t snap_frames() const {
    std::lock_guard<std::mutex> lock(mu);
    return snap.frames;
  }

  void update_phases() {
    leader.drain(Eigen::Vector3d::Zero(), 0);
    follower.drain(follower_origin, follower_yaw0);
    std::lock_guard<std::mutex> lock(mu);
    if (leader.last) snap.leader_phase = phase_name(leader.last->state.phase);
    if (follower.last) snap.follower_phase = phase_name(follower.last->state.phase);
  }

  void run(const std::atomic<bool>& stop) {
    try {
      writer = std::make_unique<sim::SimFrameWriter>(o.socket_path, 60.0);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mu);
      snap.error = e.what();
      return;
    }
    const double period = 1.0 / o.scenario.frame_rate_hz;
    double next = monotonic_s() + period;
    bool camera = true;
    while (!stop) {
      sleep_until_s(next);
      const double now = monotonic_s();
      if (camera) {
        camera = frame(now - o.t0_s);
      } else {
        update_phases();  // the follower is gone: keep the truth for the status line
      }
      next += period;
      if (monotonic_s() > next) {  // missed camera periods: dropped frames (once streaming)
        const double behind = std::floor((monotonic_s() - next) / period) + 1;
        next += behind * period;
        if (snap_frames() > 0) {
          std::lock_guard<std::mutex> lock(mu);
          snap.drops += uint64_t(behind);
        }
      }
      timespec ts{};
      ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      std::lock_guard<std::mutex> lock(mu);
      snap.cpu_s = double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
    }
  }
};

Scene::Scene(SceneOptions o) {
  const Eigen::Vector3d sp = o.setpoint_m;
  impl_ = std::make_unique<Impl>(std::move(o), sp);
}

Scene::~Scene() {
  stop();
}

void Scene::start() {
  thread_ = std::thread([this] { impl_->run(stop_); });
}

void Scene::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

SceneSnapshot Scene::snapshot() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->snap;
}

std::vector<SceneRow> Scene::rows() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->rows;
}

}  // namespace tandem::sitl
