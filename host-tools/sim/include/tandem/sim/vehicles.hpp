// The two vehicles of the closed loop, as the simulation drives them.
#pragma once

#include <stdint.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tandem/leader_fil/rig.hpp"
#include "tandem/link.hpp"
#include "tandem/proxy/proxy_core.hpp"
#include "tandem/sim/delay_line.hpp"
#include "tandem/sim/drone_emulator.hpp"
#include "tandem/sim/scenario.hpp"

namespace tandem::sim::detail {

// A drone's true pose and motion in the simulation's world (x forward, y right at the
// leader's start, z = altitude up), body rates FRD.
struct Kinematics {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // x, y, altitude
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
  Eigen::Vector3d rates_rad_s = Eigen::Vector3d::Zero();  // roll, pitch, yaw rates
};

Kinematics kinematics(const TrueState& t, const Kinematics* previous, double dt_s);
// World NED pose of a body (renderer's frame: z down, floor at 0).
Eigen::Isometry3d world_ned_from_body(const Kinematics& k);

DroneModelConfig model_config(const Scenario& s);

// A model's truth (its own frame: start at the origin, yaw 0) in the simulation's world,
// for a drone that started at `origin_m` (x, y, altitude) with yaw `yaw0_rad`.
TrueState moved_to_world(TrueState t, const Eigen::Vector3d& origin_m, double yaw0_rad);

// The leader firmware's mission parameters for a scenario (shape, height, speed, settle
// time, cycles), as `tandem param set` would send them before MissionControl Start.
std::vector<msg::ParamSet> leader_mission_params(const Scenario& s);

// Gauss-Markov wind per axis (m/s), stepped with the loop.
class Gusts {
 public:
  Gusts(double sd_m_s, double tau_s, uint64_t seed);
  void step(double dt_s);
  double x() const { return w_[0]; }
  double y() const { return w_[1]; }

 private:
  double sd_, tau_;
  uint64_t state_;
  double w_[2] = {0, 0};
  double normal();
};

// The leader: firmware under simavr flying a DroneModel, or a fixed pattern.
class Leader {
 public:
  Leader(const Scenario& s, const std::string& elf, uint64_t seed);
  void advance(double dt_s, double wind_x, double wind_y);
  const TrueState& truth() const;
  bool flying_figure() const;  // mission state Fly
  bool done() const;
  // The firmware's odometry estimate and setpoint (world, m); false before a mission.
  bool odometry(double* x, double* y, double* yaw, double* sp_x, double* sp_y) const;
  leader_fil::Rig* rig() { return rig_.get(); }

 private:
  std::unique_ptr<leader_fil::Rig> rig_;
  TrueState fixed_;
  bool started_ = false;
  double t_s_ = 0;
  const Scenario& s_;
};

// The follower's drone: ProxyCore + DroneEmulator in lockstep, navdata and AT through
// delay lines; the serial side is the follower's.
class FollowerPlant {
 public:
  FollowerPlant(const Scenario& s, uint64_t seed, const Eigen::Vector3d& start_world_m,
                double start_yaw_rad);
  // Advances to now_us; decoded serial frames from the proxy land in navs/heartbeats.
  void advance(uint64_t now_us, double wind_x, double wind_y);
  void send(const msg::Command& c, uint64_t now_us);
  TrueState truth_world() const;  // the model's truth moved into the simulation's world

  std::vector<msg::NavState> navs;
  std::vector<msg::Heartbeat> heartbeats;

 private:
  proxy::ProxyCore proxy_;
  DroneEmulator emu_;
  DelayLine<std::vector<uint8_t>> nav_delay_;
  DelayLine<std::string> at_delay_;
  Sender tx_;
  Receiver rx_;
  Eigen::Vector3d origin_m_;
  double yaw0_rad_;
};

}  // namespace tandem::sim::detail
