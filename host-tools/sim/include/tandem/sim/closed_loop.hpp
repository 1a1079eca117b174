// The closed-loop simulation of leader and follower (docs/simulation.md), in lockstep
// simulated time, deterministic for a scenario and seed:
//   leader   = the real leader ELF under simavr (leader_fil::Rig) flying one DroneModel,
//              or a fixed pattern on a stand;
//   camera   = the one renderer drawing the follower camera's view from the true poses
//              (mount, both attitudes, motion blur from the true motion, sensor noise);
//   follower = follower::Follower (pipeline + filter + controller + supervisor), its
//              Commands going through the real drone-proxy core (ProxyCore) to the
//              AR.Drone emulator (DroneEmulator) around a second DroneModel.
// Latencies are delay lines: navdata (drone -> proxy), AT (proxy -> drone), and the
// camera's readout + processing (capture -> frame handed to the follower).
#pragma once

#include <stdint.h>

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tandem/follower/follower.hpp"
#include "tandem/sim/metrics.hpp"
#include "tandem/sim/scenario.hpp"

namespace tandem::sim {

struct SimOptions {
  Scenario scenario;
  std::string leader_elf;             // required for LeaderMode::Firmware
  follower::FollowerConfig follower;  // camera, pattern, mount, gains (variant set from scenario)
};

// One row per frame (the per-frame log): both vehicles, the follower's estimate and
// command, and the truth. World frame: the leader model's (x forward, y right at start,
// z = altitude up); pattern frame: tandem::geometry's (x to the leader's back, y right, z up).
struct LogRow {
  double t_s = 0;  // capture (mid-exposure)
  follower::FrameStatus status = follower::FrameStatus::NoMarkers;
  follower::FollowerState state = follower::FollowerState::Idle;
  bool in_window = false;  // counted in the table
  bool pose_valid = false;
  Eigen::Vector3d est_m = Eigen::Vector3d::Zero();       // raw vision estimate, pattern frame
  Eigen::Vector3d filtered_m = Eigen::Vector3d::Zero();  // follower's filtered estimate
  Eigen::Vector3d true_m = Eigen::Vector3d::Zero();      // truth, pattern frame (capture time)
  Eigen::Vector3d setpoint_m = Eigen::Vector3d::Zero();
  double est_yaw_rad = 0, true_yaw_rad = 0;
  double cmd_roll = 0, cmd_pitch = 0, cmd_gaz = 0, cmd_yaw = 0;  // PCMD fractions sent
  // World frame.
  double leader_x_m = 0, leader_y_m = 0, leader_alt_m = 0, leader_yaw_rad = 0;
  double leader_odo_x_m = 0, leader_odo_y_m = 0;  // the leader firmware's odometry estimate
  double leader_sp_x_m = 0, leader_sp_y_m = 0;    // its setpoint
  double follower_x_m = 0, follower_y_m = 0, follower_alt_m = 0, follower_yaw_rad = 0;
  double follower_est_x_m = 0, follower_est_y_m = 0;  // leader odometry + vision estimate
  bool region = false;                                // rendered around the markers only
  // Angle between the gravity the follower took from NavState for this frame and the
  // scene's true gravity in the camera; -1 when it used none (use_imu_gravity off, stale).
  double imu_gravity_error_deg = -1;
};

std::string log_csv_header();
void append_log_csv(const LogRow& r, std::string* out);

// Wall time spent per part (for bench_sim; results never depend on it).
struct Profile {
  double leader_s = 0, plant_s = 0, render_s = 0, follower_s = 0, other_s = 0;
};

struct RunResult {
  Scenario scenario;
  double simulated_s = 0;
  ErrorTable paper;  // vision estimate vs setpoint (Table I: vs truth), as the paper computes it
  ErrorTable truth;  // truth vs setpoint (Table I: same as paper)
  LeaderTracking leader;  // the leader firmware's own tracking (no samples for a fixed pattern)
  size_t frames = 0, frames_ok = 0, frames_in_window = 0, frames_ok_in_window = 0;
  size_t region_frames = 0, region_redone = 0;  // rendered partially; re-rendered in full
  double region_pixels = 0;                     // summed over region frames
  double max_true_distance_error_m = 0;         // |truth - setpoint| in the window
  bool follower_followed = false;               // reached Follow
  bool leader_done = false;
  std::vector<LogRow> rows;
  std::string follower_csv;  // follower::append_csv_row of every frame
  Profile profile;
};

// The follower configuration a scenario names (follower.config, relative to
// `source_dir`, the repository), or the built-in defaults; throws ScenarioError.
follower::FollowerConfig follower_config_for(const Scenario& s, const std::string& source_dir);

class Simulation {
 public:
  explicit Simulation(const SimOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Runs the whole scenario; `progress(sim_s, total_s)` is called every simulated second.
  RunResult run(const std::function<void(double, double)>& progress = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tandem::sim
