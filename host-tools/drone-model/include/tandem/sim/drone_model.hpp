// The one dynamics model of a Parrot AR.Drone, behind its own on-board controller:
// what Parrot's control program does with AT*REF/AT*PCMD inputs, and what it reports
// in navdata. It serves the AR.Drone emulator (`tandem drone-sim`), the leader
// firmware-in-the-loop tests and the closed-loop simulation.
//
// Frames: world x/y are the drone's forward/right at start (NED-like), altitude up;
// body FRD; yaw clockwise-positive from above. Units: SI inside, drone units in
// telemetry().
//
// Model (all first-order; constants from tum_ardrone's identified prediction model and the
// SDK's defaults, each with its source in docs/simulation.md):
// - roll/pitch commands are tilt angles (fractions of euler_angle_max) reached through a
//   first-order lag; tilt accelerates the drone (g tan(tilt)) against linear drag;
// - gaz is a vertical-speed setpoint (fraction of control_vz_max), yaw a yaw-rate
//   setpoint (fraction of control_yaw), both through first-order lags;
// - PCMD flag 0 (hover) engages the drone's own velocity-nulling hover;
// - take-off climbs to a fixed height, landing descends at a fixed rate, emergency cuts
//   the motors (a flying drone falls);
// - the velocity the drone reports (its visual odometry) has white noise and a slowly
//   wandering bias; yaw drifts; altitude has sonar noise.
#pragma once

#include <cstdint>
#include <random>

#include "tandem/ardrone/navdata_types.hpp"

namespace tandem::sim {

struct DroneModelConfig {
  // Limits (the drone's configuration keys).
  double euler_angle_max_rad = 0.2094;  // control:euler_angle_max, 12 deg
  double vz_max_m_s = 0.7;              // control:control_vz_max, 700 mm/s
  double yaw_rate_max_rad_s = 1.7453;   // control:control_yaw, 100 deg/s
  double altitude_max_m = 3.0;          // control:altitude_max
  // Dynamics (tum_ardrone's identified model, cfg/StateestimationParams.cfg: c3, c1, c7, c5).
  double attitude_tau_s = 0.14;          // roll/pitch lag to the commanded tilt: 1/c3, c3 = 7 /s
  double drag_per_s = 0.58;              // linear drag c1: top speed g tan(12 deg)/0.58 = 3.6 m/s
  double vz_tau_s = 1.25;                // vertical-speed lag: 1/c7, c7 = 0.8 /s
  double yaw_tau_s = 0.04;               // yaw-rate lag: 1/c5, c5 = 25 /s
  double auto_vz_tau_s = 0.20;           // vertical lag of Parrot's automatic take-off and landing
  double hover_gain_rad_per_m_s = 0.30;  // own hover: tilt per m/s of velocity to cancel
  double takeoff_height_m = 0.80;        // where the automatic take-off ends
  double takeoff_climb_m_s = 0.60;
  double takeoff_spinup_s = 0.50;  // motors start before the climb
  double landing_descent_m_s = 0.45;
  double untrimmed_tilt_bias_rad = 0.010;  // level error until AT*FTRIM on the ground
  // Odometry and sensors.
  double velocity_noise_m_s = 0.015;      // white noise on reported vx, vy (per sample)
  double velocity_bias_walk_m_s = 0.004;  // random walk of the velocity bias, per sqrt(s)
  double velocity_bias_max_m_s = 0.03;
  double yaw_drift_rad_s = 0.0006;  // gyro drift of the reported yaw (2 deg/min)
  double attitude_noise_rad = 0.002;
  double altitude_noise_m = 0.004;
  // Battery.
  double battery_start_pct = 100;
  double battery_drain_flying_pct_s = 100.0 / 720.0;  // 12 min flight
  double battery_drain_idle_pct_s = 100.0 / 7200.0;
  double battery_low_pct = 20;
  double battery_critical_pct = 5;  // the drone lands by itself
  // Environment.
  double wind_x_m_s = 0, wind_y_m_s = 0;  // steady wind, world frame
  double drone_clock_start_s = 12.0;      // drone uptime when the model starts
};

enum class FlightPhase { Landed, SpinningUp, TakingOff, Flying, Landing, Emergency };

// True state, world frame.
struct TrueState {
  double x_m = 0, y_m = 0, altitude_m = 0;          // position
  double vx_m_s = 0, vy_m_s = 0, vz_up_m_s = 0;     // velocity, world (vz positive up)
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;  // yaw wrapped to [-pi, pi)
  double yaw_rate_rad_s = 0;
  FlightPhase phase = FlightPhase::Landed;
};

// What the drone itself reports (navdata demo option + time + the flight part of
// the state word). Protocol bits (watchdog, bootstrap, ACK, ...) are the emulator's.
struct DroneTelemetry {
  uint32_t state_bits = 0;
  ardrone::DemoOption demo;
  uint64_t drone_time_us = 0;  // since the drone booted
};

class DroneModel {
 public:
  explicit DroneModel(const DroneModelConfig& config = {}, uint64_t seed = 1);

  // AT*REF: `takeoff` is bit 9 (1 = take off / keep flying, 0 = land), `emergency` bit 8,
  // which toggles the emergency state on its rising edge.
  void set_ref(bool takeoff, bool emergency);
  // AT*PCMD: progressive = flag bit 0 (false: hover, values ignored); values in [-1, 1].
  void set_pcmd(bool progressive, double roll, double pitch, double gaz, double yaw);
  // AT*FTRIM: levels the attitude reference; ignored unless landed. Returns whether applied.
  bool flat_trim();
  // The drone lost its client for good (com lost): it lands.
  void command_link_lost();
  // AT*CONFIG of control:euler_angle_max, control_vz_max, control_yaw, altitude_max:
  // replaces the limits the PCMD fractions refer to (units as in DroneModelConfig).
  void set_limits(double euler_angle_max_rad, double vz_max_m_s, double yaw_rate_max_rad_s,
                  double altitude_max_m);

  // The wind now (world frame, m/s): gusts set by the simulation between steps.
  void set_wind(double wind_x_m_s, double wind_y_m_s) {
    config_.wind_x_m_s = wind_x_m_s;
    config_.wind_y_m_s = wind_y_m_s;
  }

  // Advances the model; internally in steps of at most 1 ms.
  void step(double dt_s);

  const TrueState& truth() const { return truth_; }
  DroneTelemetry telemetry();  // draws sensor noise: call once per navdata packet
  double time_s() const { return time_s_; }
  double battery_pct() const { return battery_pct_; }
  bool trimmed() const { return trimmed_; }
  const DroneModelConfig& config() const { return config_; }

 private:
  // What the drone's own controllers aim for in one substep.
  struct Targets {
    double roll_rad = 0, pitch_rad = 0, vz_m_s = 0, yaw_rate_rad_s = 0;
  };
  // One integration step of h <= 1 ms, in this order: phase, battery, then on the ground
  // nothing moves; in the air a fall (emergency) or the controllers' response, the move,
  // the touch-down, the odometry's wander.
  void substep(double h);
  void enter(FlightPhase p);
  void advance_phase();
  void drain_battery(double h);
  void hold_on_ground();
  void fall(double h);
  Targets control_targets() const;
  void fly(double h, const Targets& t);
  void move(double h);
  void touch_down();
  void wander_odometry(double h);
  bool airborne() const;

  DroneModelConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  TrueState truth_;
  double time_s_ = 0;
  double phase_time_s_ = 0;
  double battery_pct_;
  bool trimmed_ = false;
  bool takeoff_bit_ = false;
  bool emergency_bit_ = false;
  bool progressive_ = false;
  double cmd_roll_ = 0, cmd_pitch_ = 0, cmd_gaz_ = 0, cmd_yaw_ = 0;
  double bias_u_m_s_ = 0, bias_v_m_s_ = 0;  // odometry bias, body frame
  double yaw_error_rad_ = 0;                // reported yaw minus true yaw
};

}  // namespace tandem::sim
