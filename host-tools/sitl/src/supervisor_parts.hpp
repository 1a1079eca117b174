// The supervisor's parts (private to host-tools/sitl): the run's processes, lines and
// threads, the fault schedule and what was observed about each fault.
#pragma once

#include <atomic>
#include <deque>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "tandem/follower/follower_config.hpp"
#include "tandem/sim/scenario.hpp"
#include "tandem/sitl/avr_bridge.hpp"
#include "tandem/sitl/child.hpp"
#include "tandem/sitl/faults.hpp"
#include "tandem/sitl/line_tap.hpp"
#include "tandem/sitl/plan.hpp"
#include "tandem/sitl/pty_pair.hpp"
#include "tandem/sitl/scene.hpp"
#include "tandem/sitl/status.hpp"
#include "tandem/sitl/supervisor.hpp"
#include "tandem/sitl/udp_relay.hpp"

namespace tandem::sitl::detail {

int bound_udp(uint16_t* port);
std::string read_file(const std::string& path);
void wait_for_ports(Child& c, DroneEndpoints* e);

// Follows the follower program's CSV as it grows: rows, poses, state changes.
class FollowerTail {
 public:
  FollowerTail(std::string path, double t0_s) : path_(std::move(path)), t0_s_(t0_s) {}
  void poll();
  uint64_t rows = 0, poses = 0;
  double last_pose_s = -1;  // run time of the last frame with a pose
  std::string state = "-";
  struct Transition {
    double t_s;
    std::string state;
  };
  std::vector<Transition> transitions;
  // Frames and poses per second over the last 5 s of capture time the CSV has reached
  // (it is written in 64 KiB blocks, so the file lags the flight by a few seconds).
  double frame_rate_hz() const;
  double pose_rate_hz() const;
  double latest_s() const { return recent_.empty() ? 0 : recent_.back().first; }
  // Run time of the first frame with a pose captured after `t` (-1: none yet).
  double first_pose_after(double t) const;

 private:
  std::deque<std::pair<double, bool>> recent_;  // capture run time, pose
  std::vector<double> pose_times_;
  void line(const std::string& l);
  std::string path_;
  double t0_s_;
  size_t offset_ = 0;
  bool header_done_ = false;
  size_t c_time_ = 0, c_pose_ = 0, c_state_ = 0;
};

// A fault and what happened after it (faults.csv, result.json).
struct Observation {
  double t_s = 0;
  std::string fault, detail;
};

class Run {
 public:
  Run(const SitlOptions& o, const sim::Scenario& s, const follower::FollowerConfig& fc);
  ~Run();
  void start_all();
  int loop(const std::atomic<bool>& stop);
  void stop_all();
  void report();

 private:
  static int index(Drone d) { return d == Drone::Leader ? 0 : 1; }
  void start_emulator(Drone d);
  void start_relays(Drone d);
  void pump_follower_line();
  void pump(int timeout_ms);
  void land_follower(double grace_s);
  void apply(const FaultEvent& e);
  void watch(double t);
  bool check_children(double t);
  StatusSample sample(double t);
  void log_fault(double t, const std::string& fault, const std::string& detail);
  LinkCounters follower_link() const;

  const SitlOptions& o_;
  const sim::Scenario& s_;
  const follower::FollowerConfig& fc_;
  std::vector<FaultEvent> events_;
  size_t next_event_ = 0;
  int truth_fd_[2] = {-1, -1};
  uint16_t truth_port_[2] = {0, 0};
  DroneEndpoints ep_[2];
  std::unique_ptr<Child> sim_[2], proxy_[2], follower_;
  std::unique_ptr<UdpRelay> nav_relay_[2], at_relay_[2];
  Pty leader_pty_, proxy_pty_, follower_pty_;
  LineTap to_follower_, to_proxy_;
  std::unique_ptr<AvrBridge> avr_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<FollowerTail> tail_;
  std::ofstream faults_csv_;
  std::vector<Observation> observations_;
  double t0_ = 0, end_t_ = 0, loop_end_s_ = 0;
  bool started_follower_ = false, follower_killed_ = false;
  bool proxy_down_[2] = {false, false};
  std::string failure_, failure_reported_;
  // Watches: a restarted proxy's first NavState, a killed follower's landing, the first
  // pose after an occlusion.
  double restart_t_[2] = {-1, -1};
  uint64_t restart_navs_[2] = {0, 0};
  double follower_kill_t_ = -1, occlusion_end_t_ = -1;
  StatusSample last_;
  double next_status_ = 1, next_watch_ = 0;
};

}  // namespace tandem::sitl::detail
