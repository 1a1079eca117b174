#include "tandem/sim/drone_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem::sim {

namespace {
constexpr double kG = 9.80665;  // m/s^2
constexpr double kPi = std::numbers::pi;
constexpr double kMaxSubstep = 0.001;  // s

double wrap_pi(double a) {
  a = std::remainder(a, 2 * kPi);
  return a >= kPi ? a - 2 * kPi : a;
}
double clamp1(double v) {
  return std::clamp(std::isfinite(v) ? v : 0.0, -1.0, 1.0);
}
}  // namespace

DroneModel::DroneModel(const DroneModelConfig& config, uint64_t seed)
    : config_(config), rng_(seed), battery_pct_(config.battery_start_pct) {
  // The gyro drifts one way or the other, at a rate fixed per drone (per seed).
  if (std::uniform_int_distribution<int>(0, 1)(rng_) == 0)
    config_.yaw_drift_rad_s = -config_.yaw_drift_rad_s;
}

void DroneModel::set_ref(bool takeoff, bool emergency) {
  const bool rising = emergency && !emergency_bit_;
  emergency_bit_ = emergency;
  takeoff_bit_ = takeoff;
  if (!rising) return;
  if (truth_.phase != FlightPhase::Emergency) {
    truth_.phase = FlightPhase::Emergency;  // motors off
    phase_time_s_ = 0;
  } else if (truth_.altitude_m <= 0.0) {
    truth_.phase = FlightPhase::Landed;  // emergency cleared on the ground
    phase_time_s_ = 0;
  }
}

void DroneModel::set_pcmd(bool progressive, double roll, double pitch, double gaz, double yaw) {
  progressive_ = progressive;
  cmd_roll_ = clamp1(roll);
  cmd_pitch_ = clamp1(pitch);
  cmd_gaz_ = clamp1(gaz);
  cmd_yaw_ = clamp1(yaw);
}

bool DroneModel::flat_trim() {
  if (truth_.phase != FlightPhase::Landed) return false;
  trimmed_ = true;
  return true;
}

void DroneModel::command_link_lost() {
  if (truth_.phase == FlightPhase::Flying || truth_.phase == FlightPhase::TakingOff) {
    truth_.phase = FlightPhase::Landing;
    phase_time_s_ = 0;
  }
  takeoff_bit_ = false;
}

void DroneModel::set_limits(double euler_angle_max_rad, double vz_max_m_s,
                            double yaw_rate_max_rad_s, double altitude_max_m) {
  config_.euler_angle_max_rad = euler_angle_max_rad;
  config_.vz_max_m_s = vz_max_m_s;
  config_.yaw_rate_max_rad_s = yaw_rate_max_rad_s;
  config_.altitude_max_m = altitude_max_m;
}

bool DroneModel::airborne() const {
  return truth_.phase == FlightPhase::TakingOff || truth_.phase == FlightPhase::Flying ||
         truth_.phase == FlightPhase::Landing ||
         (truth_.phase == FlightPhase::Emergency && truth_.altitude_m > 0);
}

void DroneModel::step(double dt_s) {
  if (!(dt_s > 0)) return;
  const int n = static_cast<int>(std::ceil(dt_s / kMaxSubstep - 1e-9));
  const double h = dt_s / n;
  for (int i = 0; i < n; ++i)
    substep(h);
}

void DroneModel::enter(FlightPhase p) {
  truth_.phase = p;
  phase_time_s_ = 0;
}

void DroneModel::substep(double h) {
  time_s_ += h;
  phase_time_s_ += h;
  advance_phase();
  drain_battery(h);
  if (!airborne()) {
    hold_on_ground();
    truth_.altitude_m = 0;
    return;
  }
  if (truth_.phase == FlightPhase::Emergency) {
    fall(h);
  } else {
    fly(h, control_targets());
  }
  move(h);
  touch_down();
  wander_odometry(h);
}

// Phase transitions (Parrot's state machine, simplified).
void DroneModel::advance_phase() {
  const DroneModelConfig& c = config_;
  const TrueState& s = truth_;
  switch (s.phase) {
    case FlightPhase::Landed:
      if (takeoff_bit_ && battery_pct_ > c.battery_critical_pct) enter(FlightPhase::SpinningUp);
      break;
    case FlightPhase::SpinningUp:
      if (!takeoff_bit_) {
        enter(FlightPhase::Landed);
      } else if (phase_time_s_ >= c.takeoff_spinup_s) {
        enter(FlightPhase::TakingOff);
      }
      break;
    case FlightPhase::TakingOff:
      if (!takeoff_bit_) {
        enter(FlightPhase::Landing);
      } else if (s.altitude_m >= c.takeoff_height_m - 0.02) {
        // Parrot's take-off ends in its own altitude hold at the take-off height: without
        // this the slow gaz response (vz_tau_s) would coast the last climb rate upwards.
        truth_.vz_up_m_s = 0;
        enter(FlightPhase::Flying);
      }
      break;
    case FlightPhase::Flying:
      if (!takeoff_bit_ || battery_pct_ <= c.battery_critical_pct) enter(FlightPhase::Landing);
      break;
    case FlightPhase::Landing:
    case FlightPhase::Emergency:
      break;
  }
}

void DroneModel::drain_battery(double h) {
  const DroneModelConfig& c = config_;
  battery_pct_ =
      std::max(0.0, battery_pct_ - h * (airborne() && truth_.phase != FlightPhase::Emergency
                                            ? c.battery_drain_flying_pct_s
                                            : c.battery_drain_idle_pct_s));
}

// On the ground: no motion, level, no turn.
void DroneModel::hold_on_ground() {
  TrueState& s = truth_;
  s.vx_m_s = s.vy_m_s = s.vz_up_m_s = 0;
  s.roll_rad = s.pitch_rad = 0;
  s.yaw_rate_rad_s = 0;
}

// Motors off: ballistic fall with drag, no control.
void DroneModel::fall(double h) {
  const DroneModelConfig& c = config_;
  TrueState& s = truth_;
  s.vz_up_m_s -= kG * h;
  s.vx_m_s -= c.drag_per_s * s.vx_m_s * h;
  s.vy_m_s -= c.drag_per_s * s.vy_m_s * h;
}

// What the drone's controllers aim for this substep: the pilot's PCMD when flying in
// progressive mode, else its own hover; the automatic take-off and landing climb rates.
DroneModel::Targets DroneModel::control_targets() const {
  const DroneModelConfig& c = config_;
  const TrueState& s = truth_;
  const double cy = std::cos(s.yaw_rad), sy = std::sin(s.yaw_rad);
  // Body velocity (forward u, right v).
  const double u = s.vx_m_s * cy + s.vy_m_s * sy;
  const double v = -s.vx_m_s * sy + s.vy_m_s * cy;
  Targets t;
  if (s.phase == FlightPhase::Flying && progressive_) {
    const double bias = trimmed_ ? 0.0 : c.untrimmed_tilt_bias_rad;
    t.roll_rad = cmd_roll_ * c.euler_angle_max_rad + bias;
    t.pitch_rad = cmd_pitch_ * c.euler_angle_max_rad - bias;
    t.vz_m_s = cmd_gaz_ * c.vz_max_m_s;
    t.yaw_rate_rad_s = cmd_yaw_ * c.yaw_rate_max_rad_s;
  } else {
    // The drone's own hover: tilt against the velocity (nose up brakes forward motion).
    t.roll_rad =
        std::clamp(-c.hover_gain_rad_per_m_s * v, -c.euler_angle_max_rad, c.euler_angle_max_rad);
    t.pitch_rad =
        std::clamp(c.hover_gain_rad_per_m_s * u, -c.euler_angle_max_rad, c.euler_angle_max_rad);
  }
  // The automatic take-off slows down as it nears its height instead of overshooting.
  if (s.phase == FlightPhase::TakingOff) {
    t.vz_m_s = std::min(c.takeoff_climb_m_s, 2.5 * (c.takeoff_height_m - s.altitude_m) + 0.05);
  }
  if (s.phase == FlightPhase::Landing) t.vz_m_s = -c.landing_descent_m_s;
  // Approach altitude_max smoothly (the drone's altitude loop does not overshoot it).
  t.vz_m_s = std::min(t.vz_m_s, 2.0 * (c.altitude_max_m - s.altitude_m));
  return t;
}

// First-order responses to the targets, then tilt accelerates the drone against drag.
void DroneModel::fly(double h, const Targets& t) {
  const DroneModelConfig& c = config_;
  TrueState& s = truth_;
  const double cy = std::cos(s.yaw_rad), sy = std::sin(s.yaw_rad);
  s.roll_rad += (t.roll_rad - s.roll_rad) * h / c.attitude_tau_s;
  s.pitch_rad += (t.pitch_rad - s.pitch_rad) * h / c.attitude_tau_s;
  // Take-off and landing are Parrot's own programs, faster than the gaz response.
  const bool automatic = s.phase == FlightPhase::TakingOff || s.phase == FlightPhase::Landing;
  s.vz_up_m_s += (t.vz_m_s - s.vz_up_m_s) * h / (automatic ? c.auto_vz_tau_s : c.vz_tau_s);
  s.vz_up_m_s = std::min(s.vz_up_m_s, 2.0 * (c.altitude_max_m - s.altitude_m));
  s.yaw_rate_rad_s += (t.yaw_rate_rad_s - s.yaw_rate_rad_s) * h / c.yaw_tau_s;

  // Tilt accelerates: pitch nose-up pushes backwards, roll right pushes right.
  const double a_u = -kG * std::tan(s.pitch_rad);
  const double a_v = kG * std::tan(s.roll_rad);
  const double ax = a_u * cy - a_v * sy - c.drag_per_s * (s.vx_m_s - c.wind_x_m_s);
  const double ay = a_u * sy + a_v * cy - c.drag_per_s * (s.vy_m_s - c.wind_y_m_s);
  s.vx_m_s += ax * h;
  s.vy_m_s += ay * h;
}

void DroneModel::move(double h) {
  TrueState& s = truth_;
  s.x_m += s.vx_m_s * h;
  s.y_m += s.vy_m_s * h;
  s.altitude_m += s.vz_up_m_s * h;
  s.yaw_rad = wrap_pi(s.yaw_rad + s.yaw_rate_rad_s * h);
}

// At or below the ground: a landing ends; anything but a take-off stops.
void DroneModel::touch_down() {
  TrueState& s = truth_;
  if (s.altitude_m > 0) return;
  s.altitude_m = 0;
  if (s.phase == FlightPhase::Landing) enter(FlightPhase::Landed);
  if (s.phase != FlightPhase::TakingOff) hold_on_ground();
}

// The odometry bias wanders while flying (texture and lighting under the drone change).
void DroneModel::wander_odometry(double h) {
  const DroneModelConfig& c = config_;
  const double walk = c.velocity_bias_walk_m_s * std::sqrt(h);
  bias_u_m_s_ = std::clamp(bias_u_m_s_ + walk * unit_normal_(rng_), -c.velocity_bias_max_m_s,
                           c.velocity_bias_max_m_s);
  bias_v_m_s_ = std::clamp(bias_v_m_s_ + walk * unit_normal_(rng_), -c.velocity_bias_max_m_s,
                           c.velocity_bias_max_m_s);
  yaw_error_rad_ += c.yaw_drift_rad_s * h;
}

DroneTelemetry DroneModel::telemetry() {
  const DroneModelConfig& c = config_;
  const TrueState& s = truth_;
  DroneTelemetry t;
  // Bits a healthy drone always shows (cf. the real capture 0x4F8000D0).
  t.state_bits = ardrone::state::kAltitudeControl | ardrone::state::kCameraReady |
                 ardrone::state::kPicVersionOk | ardrone::state::kAtCodecThreadOn |
                 ardrone::state::kNavdataThreadOn | ardrone::state::kVideoThreadOn |
                 ardrone::state::kAcquisitionThreadOn;
  const bool flying = s.phase == FlightPhase::TakingOff || s.phase == FlightPhase::Flying ||
                      s.phase == FlightPhase::Landing || s.phase == FlightPhase::SpinningUp;
  if (flying) t.state_bits |= ardrone::state::kFlying;
  if (s.phase == FlightPhase::Emergency) t.state_bits |= ardrone::state::kEmergency;
  if (battery_pct_ < c.battery_low_pct) t.state_bits |= ardrone::state::kLowBattery;

  using ardrone::CtrlMajor;
  CtrlMajor major = CtrlMajor::Landed;
  switch (s.phase) {
    case FlightPhase::Landed:
      major = CtrlMajor::Landed;
      break;
    case FlightPhase::SpinningUp:
    case FlightPhase::TakingOff:
      major = CtrlMajor::TakingOff;
      break;
    case FlightPhase::Flying:
      major = progressive_ ? CtrlMajor::Flying : CtrlMajor::Hovering;
      break;
    case FlightPhase::Landing:
      major = CtrlMajor::Landing;
      break;
    case FlightPhase::Emergency:
      major = CtrlMajor::Default;
      break;
  }
  t.demo.ctrl_state = ardrone::make_ctrl_state(major, 0);
  t.demo.battery_percent = static_cast<uint32_t>(std::lround(battery_pct_));

  const bool in_air = airborne();
  const double att_noise = in_air ? c.attitude_noise_rad : c.attitude_noise_rad * 0.2;
  const double kMdeg = 180000.0 / kPi;
  t.demo.theta_mdeg = static_cast<float>((s.pitch_rad + att_noise * unit_normal_(rng_)) * kMdeg);
  t.demo.phi_mdeg = static_cast<float>((s.roll_rad + att_noise * unit_normal_(rng_)) * kMdeg);
  t.demo.psi_mdeg = static_cast<float>(wrap_pi(s.yaw_rad + yaw_error_rad_) * kMdeg);
  const double alt =
      in_air ? std::max(0.0, s.altitude_m + c.altitude_noise_m * unit_normal_(rng_)) : 0.0;
  t.demo.altitude_mm = static_cast<int32_t>(std::lround(alt * 1000));
  const double cy = std::cos(s.yaw_rad), sy = std::sin(s.yaw_rad);
  const double u = s.vx_m_s * cy + s.vy_m_s * sy;
  const double v = -s.vx_m_s * sy + s.vy_m_s * cy;
  const double vel_noise = in_air ? c.velocity_noise_m_s : c.velocity_noise_m_s * 0.05;
  const double bu = in_air ? bias_u_m_s_ : 0, bv = in_air ? bias_v_m_s_ : 0;
  t.demo.vx_mm_s = static_cast<float>((u + bu + vel_noise * unit_normal_(rng_)) * 1000);
  t.demo.vy_mm_s = static_cast<float>((v + bv + vel_noise * unit_normal_(rng_)) * 1000);
  t.demo.vz_mm_s =
      static_cast<float>((-s.vz_up_m_s + (in_air ? vel_noise * unit_normal_(rng_) : 0)) * 1000);
  t.drone_time_us = static_cast<uint64_t>(std::llround((c.drone_clock_start_s + time_s_) * 1e6));
  return t;
}

}  // namespace tandem::sim
