// The follower's camera in SITL: receives both emulators' truth side channels, and at the
// camera rate renders the follower camera's view with the one renderer (as `tandem sim`
// does: host-tools/sim camera_scene) into the follower's sim: socket, stamped with the
// capture time on CLOCK_MONOTONIC. While the markers are in view only the region around
// them is drawn (the rest of the frame is black); --occlude hides the pattern. A thread.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tandem/follower/frame_pipeline.hpp"
#include "tandem/sim/scenario.hpp"
#include "tandem/sitl/faults.hpp"
#include "tandem/sitl/metrics.hpp"

namespace tandem::sitl {

struct SceneOptions {
  sim::Scenario scenario;
  follower::PipelineConfig pipeline;
  Eigen::Vector3d setpoint_m = Eigen::Vector3d::Zero();  // the follower's (follower.yaml)
  int leader_truth_fd = -1, follower_truth_fd = -1;      // bound UDP sockets, owned
  std::string socket_path;                               // the follower's sim: socket
  FaultOptions faults;
  bool full_frames = false;
  double t0_s = 0;                             // run start (monotonic_s)
  std::function<bool()> leader_flying_figure;  // from the firmware's status
};

struct SceneSnapshot {
  uint64_t frames = 0, drops = 0;  // frames written; camera periods missed
  uint64_t full_frames = 0;
  uint64_t truth_lost = 0;  // side-channel datagrams missing (sequence gaps)
  std::string leader_phase = "-", follower_phase = "-";
  double leader_alt_m = 0, follower_alt_m = 0;
  double render_ms_max = 0, render_ms_sum = 0;
  double cpu_s = 0;
  std::string error;  // cannot connect, follower gone
};

class Scene {
 public:
  explicit Scene(SceneOptions o);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  void start();
  void stop();
  SceneSnapshot snapshot() const;
  std::vector<SceneRow> rows() const;  // after stop()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

// Where the follower's drone starts in the simulation's world (as tandem sim places it:
// the setpoint behind the leader's start plus the scenario's offset), and its yaw.
void follower_start(const sim::Scenario& s, const follower::PipelineConfig& pc,
                    const Eigen::Vector3d& setpoint_m, Eigen::Vector3d* origin_m, double* yaw0_rad);

}  // namespace tandem::sitl
