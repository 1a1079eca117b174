// The AR.Drone model: take-off/landing/emergency transitions, command semantics and
// signs (tilt = acceleration, gaz/yaw = rates, flag 0 = hover), frames at yaw 90 deg,
// sensor noise, determinism per seed; and its conversion into NavState.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "tandem/ardrone/navstate_conversion.hpp"
#include "tandem/sim/drone_model.hpp"

using namespace tandem;
using sim::DroneModel;
using sim::FlightPhase;

namespace {
constexpr double kPi = std::numbers::pi;

void run(DroneModel& d, double seconds, double dt = 0.005) {
  for (double t = 0; t < seconds; t += dt)
    d.step(dt);
}

DroneModel flying(uint64_t seed = 1) {
  DroneModel d({}, seed);
  d.flat_trim();
  d.set_ref(true, false);
  d.set_pcmd(false, 0, 0, 0, 0);
  run(d, 5);
  REQUIRE(d.truth().phase == FlightPhase::Flying);
  return d;
}
}  // namespace

TEST_CASE("take-off climbs to the take-off height and hovers, landing comes down",
          "[drone-model]") {
  DroneModel d;
  CHECK(d.truth().phase == FlightPhase::Landed);
  CHECK(d.flat_trim());
  d.set_ref(true, false);
  run(d, 0.3);
  CHECK(d.truth().phase == FlightPhase::SpinningUp);
  CHECK(d.truth().altitude_m == 0);
  run(d, 4);
  CHECK(d.truth().phase == FlightPhase::Flying);
  CHECK(d.truth().altitude_m == Approx(0.8).margin(0.1));
  CHECK_FALSE(d.flat_trim());  // only on the ground
  const auto t = d.telemetry();
  CHECK((t.state_bits & ardrone::state::kFlying) != 0);
  CHECK((t.demo.ctrl_state >> 16) == static_cast<uint32_t>(ardrone::CtrlMajor::Hovering));
  d.set_ref(false, false);
  run(d, 0.5);
  CHECK(d.truth().phase == FlightPhase::Landing);
  CHECK((d.telemetry().demo.ctrl_state >> 16) ==
        static_cast<uint32_t>(ardrone::CtrlMajor::Landing));
  run(d, 3);
  CHECK(d.truth().phase == FlightPhase::Landed);
  CHECK(d.truth().altitude_m == 0);
}

TEST_CASE("tilt commands accelerate to the drag-limited speed, with AR.Drone signs",
          "[drone-model]") {
  DroneModel d = flying();
  // Pitch -1: nose down, flies forward (yaw 0: world +x).
  d.set_pcmd(true, 0, -1, 0, 0);
  run(d, 10);
  const double v_top = 9.80665 * std::tan(0.2094) / d.config().drag_per_s;
  CHECK(d.truth().vx_m_s == Approx(v_top).epsilon(0.03));
  CHECK(std::fabs(d.truth().vy_m_s) < 0.01);
  // Roll +0.5: right side down, drifts right (+y) and stops going forward.
  d.set_pcmd(true, 0.5, 0, 0, 0);
  run(d, 10);
  CHECK(d.truth().vy_m_s > 1.5);
  CHECK(std::fabs(d.truth().vx_m_s) < 0.05);
  // Flag 0: the drone's own hover brings it to rest.
  d.set_pcmd(false, 1, 1, 1, 1);  // values ignored
  run(d, 6);
  CHECK(std::hypot(d.truth().vx_m_s, d.truth().vy_m_s) < 0.02);
  CHECK(std::fabs(d.truth().vz_up_m_s) < 0.01);
}

TEST_CASE("gaz is a vertical speed, yaw a rate, clockwise positive", "[drone-model]") {
  DroneModel d = flying();
  const double h0 = d.truth().altitude_m;
  const double v0 = d.truth().vz_up_m_s;  // the take-off's last climb still decaying
  d.set_pcmd(true, 0, 0, 0.5, 0);
  run(d, 2);
  // First-order lag from v0 to 0.35 m/s: v(t) = 0.35 + (v0 - 0.35) e^(-t/tau),
  // h(t) = 0.35 t + (v0 - 0.35) tau (1 - e^(-t/tau)).
  const double tau = d.config().vz_tau_s, reach = 1 - std::exp(-2 / tau);
  CHECK(d.truth().vz_up_m_s == Approx(0.35 + (v0 - 0.35) * (1 - reach)).epsilon(0.02));
  CHECK(d.truth().altitude_m - h0 == Approx(0.35 * 2 + (v0 - 0.35) * tau * reach).epsilon(0.05));
  d.set_pcmd(true, 0, 0, 0, 0.5);
  run(d, 1);
  CHECK(d.truth().yaw_rate_rad_s == Approx(0.5 * 1.7453).epsilon(0.01));
  CHECK(d.truth().yaw_rad > 0.6);  // clockwise seen from above = positive
  // Altitude is capped at altitude_max.
  d.set_pcmd(true, 0, 0, 1, 0);
  run(d, 10);
  CHECK(d.truth().altitude_m <= 3.0 + 0.05);
}

TEST_CASE("at yaw +90 deg, nose-down flight goes to world +y (right of the start)",
          "[drone-model]") {
  DroneModel d = flying();
  d.set_pcmd(true, 0, 0, 0, 1);
  while (d.truth().yaw_rad < kPi / 2 - 0.02)
    d.step(0.001);
  d.set_pcmd(false, 0, 0, 0, 0);
  run(d, 3);
  // The yaw-rate lag (0.04 s at 1.75 rad/s) carries it about 0.07 rad further.
  CHECK(d.truth().yaw_rad > kPi / 2 - 0.05);
  CHECK(d.truth().yaw_rad < kPi / 2 + 0.35);
  const double yaw = d.truth().yaw_rad;
  d.set_pcmd(true, 0, -0.5, 0, 0);
  run(d, 4);
  CHECK(d.truth().vy_m_s > 1.0);
  CHECK(std::fabs(d.truth().vx_m_s) < 0.25 * d.truth().vy_m_s + std::fabs(std::cos(yaw)) * 2.5);
  // The reported body velocity is forward (vx), not sideways.
  const auto t = d.telemetry();
  CHECK(t.demo.vx_mm_s > 1000);
  CHECK(std::fabs(t.demo.vy_mm_s) < 300);
}

TEST_CASE("emergency cuts the motors and a second toggle on the ground clears it",
          "[drone-model]") {
  DroneModel d = flying();
  d.set_ref(true, true);
  run(d, 0.05);
  CHECK(d.truth().phase == FlightPhase::Emergency);
  CHECK((d.telemetry().state_bits & ardrone::state::kEmergency) != 0);
  run(d, 2);
  CHECK(d.truth().altitude_m == 0);  // fell
  d.set_ref(false, false);
  d.set_ref(false, true);  // rising edge on the ground
  CHECK(d.truth().phase == FlightPhase::Landed);
}

TEST_CASE("link loss lands, low battery is flagged, critical battery lands", "[drone-model]") {
  DroneModel d = flying();
  d.command_link_lost();
  run(d, 3);
  CHECK(d.truth().phase == FlightPhase::Landed);
  sim::DroneModelConfig c;
  c.battery_start_pct = 21;
  c.battery_drain_flying_pct_s = 1.0;
  DroneModel e(c, 3);
  e.set_ref(true, false);
  run(e, 4);
  CHECK((e.telemetry().state_bits & ardrone::state::kLowBattery) != 0);
  run(e, 20);
  CHECK(e.truth().phase == FlightPhase::Landed);  // landed by itself at 5 %
}

TEST_CASE("reported odometry: noise, bounded bias, yaw drift, deterministic per seed",
          "[drone-model]") {
  DroneModel d = flying(7);
  double sum = 0, sum2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    d.step(0.005);
    const double v = d.telemetry().demo.vx_mm_s;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(sd == Approx(15).margin(5));     // white noise, mm/s
  CHECK(std::fabs(mean) < 30 + 3 * 15);  // bias bounded by 30 mm/s
  DroneModel a = flying(11), b = flying(11), other = flying(12);
  run(a, 1);
  run(b, 1);
  run(other, 1);
  CHECK(a.telemetry().demo.vx_mm_s == b.telemetry().demo.vx_mm_s);
  CHECK(a.telemetry().demo.vx_mm_s != other.telemetry().demo.vx_mm_s);
}

TEST_CASE("telemetry converts to the protocol's NavState", "[drone-model][navstate]") {
  DroneModel d = flying();
  d.set_pcmd(true, 0.2, -0.3, 0, 0.1);
  run(d, 2);
  const auto t = d.telemetry();
  msg::NavState n;
  REQUIRE(ardrone::to_navstate(t.state_bits, 1234567, t.demo,
                               static_cast<uint32_t>(t.drone_time_us), false, &n));
  CHECK(n.flags.has(msg::NavFlags::kFlying));
  CHECK_FALSE(n.flags.has(msg::NavFlags::kTimeFromProxy));
  CHECK(n.ctrl_state == msg::CtrlState::Flying);
  CHECK(n.navdata_seq == (1234567 & 0xFFFF));
  CHECK(n.yaw_mrad.raw() == Approx(t.demo.psi_mdeg * kPi / 180).margin(0.51));
  CHECK(n.roll_mrad.raw() == Approx(t.demo.phi_mdeg * kPi / 180).margin(0.51));
  CHECK(n.vx_mm_s.raw() == Approx(t.demo.vx_mm_s).margin(0.51));
  CHECK(n.altitude_mm.raw() == t.demo.altitude_mm);
  // Yaw wraps into [-pi, pi); non-finite input is refused.
  ardrone::DemoOption demo;
  demo.psi_mdeg = 270000;  // 270 deg = -90 deg
  REQUIRE(ardrone::to_navstate(0, 0, demo, 0, true, &n));
  CHECK(n.yaw_mrad.raw() == -1571);
  CHECK(n.flags.has(msg::NavFlags::kTimeFromProxy));
  demo.vx_mm_s = NAN;
  CHECK_FALSE(ardrone::to_navstate(0, 0, demo, 0, true, &n));
  // Saturation and the battery clamp.
  demo = {};
  demo.vx_mm_s = 1e6f;
  demo.battery_percent = 250;
  demo.altitude_mm = 100000;
  demo.ctrl_state = ardrone::make_ctrl_state(static_cast<ardrone::CtrlMajor>(42), 300);
  REQUIRE(ardrone::to_navstate(0, 0, demo, 0, false, &n));
  CHECK(n.vx_mm_s.raw() == 32767);
  CHECK(n.battery_pct.raw() == 100);
  CHECK(n.altitude_mm.raw() == 32767);
  CHECK(n.ctrl_state == msg::CtrlState::Default);
  CHECK(n.ctrl_minor == 255);
}
