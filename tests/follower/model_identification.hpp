// The gain derivation's inputs, measured on the one AR.Drone model: open-loop PCMD steps
// from a hover (docs/follower.md, control). Each axis is read as a first-order lag:
//   tilt      roll fraction u -> tilt angle, lag tau_att; K = g tan(tilt_final) / u
//             (acceleration per unit command)
//   drag      dv/dt = K u - drag v, read from the velocity late in the step
//   vertical  gaz fraction -> climb rate, gain vz_per_frac, lag tau_vz
//   yaw       yaw fraction -> yaw rate, gain yaw_rate_per_frac, lag tau_yaw
#pragma once

#include <cmath>
#include <vector>

#include "tandem/sim/drone_model.hpp"

namespace tandem::follower_test {

struct IdentifiedModel {
  double tilt_tau_s = 0, accel_per_frac_m_s2 = 0, drag_per_s = 0;
  double vz_tau_s = 0, vz_per_frac_m_s = 0;
  double yaw_tau_s = 0, yaw_rate_per_frac_rad_s = 0;
};

namespace detail {

inline sim::DroneModel hovering_model(const sim::DroneModelConfig& c) {
  sim::DroneModel m(c, 7);
  m.flat_trim();
  m.set_ref(true, false);
  for (int i = 0; i < 20000 && m.truth().phase != sim::FlightPhase::Flying; ++i)
    m.step(1e-3);
  m.set_pcmd(false, 0, 0, 0, 0);
  m.step(2.0);
  return m;
}

// Time for `series` (sampled every 1 ms from the step) to reach 63.2 % of `final`.
inline double time_constant_s(const std::vector<double>& series, double start, double final) {
  for (size_t i = 0; i < series.size(); ++i) {
    if ((series[i] - start) / (final - start) >= 1 - std::exp(-1.0)) return double(i + 1) * 1e-3;
  }
  return -1;
}

}  // namespace detail

inline IdentifiedModel identify_drone_model(const sim::DroneModelConfig& c = {}) {
  constexpr double kG = 9.80665, kU = 0.2;
  IdentifiedModel id;
  {  // roll step: tilt lag, acceleration gain, drag
    sim::DroneModel m = detail::hovering_model(c);
    const double yaw = m.truth().yaw_rad;
    const double roll0 = m.truth().roll_rad;
    std::vector<double> roll, v;
    m.set_pcmd(true, kU, 0, 0, 0);
    for (int i = 0; i < 8000; ++i) {
      m.step(1e-3);
      roll.push_back(m.truth().roll_rad);
      v.push_back(-std::sin(yaw) * m.truth().vx_m_s + std::cos(yaw) * m.truth().vy_m_s);
    }
    const double tilt = roll.back();
    id.tilt_tau_s = detail::time_constant_s(roll, roll0, tilt);
    id.accel_per_frac_m_s2 = kG * std::tan(tilt) / kU;
    // Late in the step the tilt is constant: drag = (g tan(tilt) - dv/dt) / v.
    const size_t a = 4000, b = 7999;
    const double dv_dt = (v[b] - v[a]) / (double(b - a) * 1e-3), v_mid = 0.5 * (v[a] + v[b]);
    id.drag_per_s = (kG * std::tan(tilt) - dv_dt) / v_mid;
  }
  {  // gaz step
    sim::DroneModel m = detail::hovering_model(c);
    std::vector<double> vz;
    m.set_pcmd(true, 0, 0, kU, 0);
    for (int i = 0; i < 8000; ++i) {
      m.step(1e-3);
      vz.push_back(m.truth().vz_up_m_s);
    }
    id.vz_per_frac_m_s = vz.back() / kU;
    id.vz_tau_s = detail::time_constant_s(vz, 0, vz.back());
  }
  {  // yaw step
    sim::DroneModel m = detail::hovering_model(c);
    std::vector<double> r;
    m.set_pcmd(true, 0, 0, 0, kU);
    for (int i = 0; i < 1000; ++i) {
      m.step(1e-3);
      r.push_back(m.truth().yaw_rate_rad_s);
    }
    id.yaw_rate_per_frac_rad_s = r.back() / kU;
    id.yaw_tau_s = detail::time_constant_s(r, 0, r.back());
  }
  return id;
}

// Gains for a critically damped (zeta = 1) closed loop of natural frequency wn (rad/s)
// on each identified plant (docs/follower.md, control):
//   horizontal  K/(s (s + drag))         u = kp e - kd v:  kp = wn^2 / K, kd = (2 wn - drag) / K
//   vertical    V/(s (tau_vz s + 1))     kp = wn^2 tau_vz / V,   kd = (2 wn tau_vz - 1) / V
//   yaw         bearing' = -Y u          kp = wn / Y (first order, time constant 1 / wn)
struct DerivedGains {
  double horizontal_kp, horizontal_kd, height_kp, height_kd, yaw_kp;
};

inline DerivedGains derive_gains(const IdentifiedModel& id, double horizontal_wn, double height_wn,
                                 double yaw_wn) {
  DerivedGains g;
  g.horizontal_kp = horizontal_wn * horizontal_wn / id.accel_per_frac_m_s2;
  g.horizontal_kd = (2 * horizontal_wn - id.drag_per_s) / id.accel_per_frac_m_s2;
  g.height_kp = height_wn * height_wn * id.vz_tau_s / id.vz_per_frac_m_s;
  g.height_kd = (2 * height_wn * id.vz_tau_s - 1) / id.vz_per_frac_m_s;
  g.yaw_kp = yaw_wn / id.yaw_rate_per_frac_rad_s;
  return g;
}

// The design frequencies behind follower.yaml (rad/s).
constexpr double kHorizontalWn = 1.5, kHeightWn = 1.2, kYawWn = 3.0;

}  // namespace tandem::follower_test
