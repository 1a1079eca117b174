// Firmware in the loop: the real leader ELF, unmodified, under simavr, flying the AR.Drone
// model (host-tools/drone-model) over UART0, NavState at the drone's navdata rate
// (15 Hz demo mode unless stated). Simulated time only.
//
// Tracking bounds asserted (the figures reached are printed with -s):
//   odometry estimate vs setpoint, every figure:            <= 80 mm
//   true position vs setpoint, drift-free odometry:         <= 100 mm
//   true position vs setpoint, realistic odometry:          <= 80 mm + the odometry's own
//     error |true - estimate|, itself <= 30 mm/s (the model's bias bound) * flight time
//     + 100 mm: the firmware cannot see its visual odometry drift
//   estimated yaw vs setpoint yaw (circle):                 <= 80 mrad
//   true yaw vs the radial direction (circle):              <= 80 mrad + the yaw drift
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tandem/leader/params.hpp"
#include "tandem/leader/trajectory.hpp"
#include "tandem/leader_fil/rig.hpp"
#include "tandem/leader_fil/tracking.hpp"
#include "tandem/test/waypoints.hpp"

using namespace tandem;
using namespace tandem::leader;
using namespace tandem::leader_fil;
using msg::CommandMode;
using Values = std::initializer_list<std::pair<ParamId, int>>;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTrackEstimateMm = 80, kTrackTrueMm = 100, kYawMrad = 80;

RigOptions options(double hz = 15, const char* elf = TANDEM_LEADER_ELF) {
  RigOptions o;
  o.elf = elf;
  o.navdata_hz = hz;
  return o;
}

void set_param(Rig& rig, ParamId id, int32_t value) {
  msg::ParamSet s;
  s.index = static_cast<uint8_t>(id);
  s.value = value;
  rig.send(s);
}

// Link up, parameters, start; returns the host's plan of the same figure.
Trajectory start(Rig& rig, Values values) {
  rig.run(0.5);
  Params host;
  for (const auto& [id, v] : values) {
    set_param(rig, id, v);
    REQUIRE(host.set(static_cast<uint8_t>(id), v) == msg::ParamStatus::Ok);
  }
  rig.run(0.2);
  rig.start_mission();
  Trajectory t;
  REQUIRE(t.plan(host, nullptr) == PlanResult::Ok);
  return t;
}

bool until_done(Rig& rig, double max_s) {
  return rig.run_until([&] { return rig.text_time("state done").has_value(); }, max_s);
}

std::vector<std::string> states(const Rig& rig) {
  std::vector<std::string> s;
  for (const auto& t : rig.texts)
    if (t.msg.rfind("state ", 0) == 0) s.push_back(t.msg.substr(6, t.msg.find(':') - 6));
  return s;
}

void log_texts(const Rig& rig) {
  for (const auto& t : rig.texts)
    UNSCOPED_INFO(t.t_s << " s: " << t.msg);
}

// The AVR flies exactly the figure the host core plans (the vectors prove the maths
// bit-identical; this checks the wiring: parameters, clock, units of the status).
void check_setpoints(const Rig& rig, const Trajectory& host, double v_max) {
  double worst = 0;
  for (const auto& s : rig.statuses) {
    if (s.msg.state != msg::MissionState::Fly) continue;
    const Setpoint h = host.at(s.msg.mission_time_ms.raw() * 1000u);
    worst = std::max(worst, std::hypot(s.msg.setpoint_x_mm.raw() - h.x.raw() / 256.0,
                                       s.msg.setpoint_y_mm.raw() - h.y.raw() / 256.0));
  }
  INFO("reported setpoint vs host figure at the reported time: " << worst << " mm");
  CHECK(worst <= 1.0 + v_max * 0.001);  // mm rounding + the ms clock in the status
}

void check_flight_commands(const Rig& rig, double start_s) {
  // Before the mission: nothing but Land (on the ground). One take-off, no flat trim or
  // take-off once airborne, no emergency ever.
  int takeoff_runs = 0;
  CommandMode prev = CommandMode::Land;
  for (const auto& c : rig.commands) {
    if (c.t_s < start_s) CHECK(c.msg.mode == CommandMode::Land);
    if (c.msg.mode == CommandMode::TakeOff && prev != CommandMode::TakeOff) ++takeoff_runs;
    CHECK(c.msg.mode != CommandMode::Emergency);
    if (c.truth.alt_m > 0.3) CHECK(c.msg.mode != CommandMode::FlatTrim);
    prev = c.msg.mode;
  }
  CHECK(takeoff_runs == 1);
  CHECK(rig.rx_errors() == 0);  // every byte the firmware sent was a valid frame
}

TrackingStats report(const char* name, const Rig& rig) {
  const TrackingStats t = tracking(rig);
  std::printf(
      "%s: %zu samples; estimate vs setpoint max %.0f rms %.0f mm; true vs setpoint max %.0f "
      "rms %.0f mm; odometry drift max %.0f mm; altitude %.0f mm; yaw %.0f mrad\n",
      name, t.samples, t.max_estimate_mm, t.rms_estimate_mm, t.max_true_mm, t.rms_true_mm,
      t.max_odometry_mm, t.max_alt_mm, t.max_yaw_mrad);
  return t;
}

// How long the figure was flown (Fly until SettleEnd).
double fly_time(const Rig& rig) {
  const auto fly = rig.text_time("state fly");
  const auto end = rig.text_time("state settled");
  return fly && end ? *end - *fly : 0;
}

}  // namespace

TEST_CASE("take-off and hover mission", "[fil]") {
  Rig rig(options());
  start(rig, {{ParamId::Shape, 0}, {ParamId::HoverTimeS, 5}, {ParamId::AltitudeMm, 1200}});
  const double start_s = rig.time_s();
  REQUIRE(until_done(rig, 40));
  log_texts(rig);
  const std::vector<std::string> expected = {"wait", "ready",   "trim", "takeoff", "settle",
                                             "fly",  "settled", "land", "done"};
  CHECK(states(rig) == expected);
  CHECK(rig.truth().phase == sim::FlightPhase::Landed);
  CHECK(rig.drone().trimmed());  // flat trim happened on the ground
  // Held the height (the model's own take-off stops at 0.8 m; the firmware climbs on).
  double alt_err = 0;
  for (const auto& s : rig.statuses)
    if (s.msg.state == msg::MissionState::Fly)
      alt_err = std::max(alt_err, std::fabs(s.truth.alt_m * 1000 - 1200));
  INFO("true height vs 1200 mm while hovering: max " << alt_err << " mm");
  // The identified vertical lag (1.25 s) against the firmware's altitude P gain (1 /s) is
  // an under-damped loop (zeta 0.45): the climb from 0.8 m has not settled within the 3 s
  // settle time (measured 95 mm; 5 mm with the former 0.20 s lag).
  CHECK(alt_err <= 150);
  const TrackingStats t = report("hover", rig);
  CHECK(t.max_estimate_mm <= kTrackEstimateMm);
  check_flight_commands(rig, start_s);
  CHECK(rig.heartbeats.size() >= 15);
  CHECK(rig.heartbeats.back().msg.failsafe == msg::FailsafeLevel::None);
}

TEST_CASE("line mission: 1.5 m x 6, tracked on odometry, drift is the odometry's", "[fil]") {
  Rig rig(options());
  const Trajectory host = start(rig, {{ParamId::Shape, 1}});
  const double start_s = rig.time_s();
  REQUIRE(until_done(rig, 120));
  log_texts(rig);
  CHECK(fly_time(rig) == Approx(host.duration_us() * 1e-6).margin(0.15));
  check_setpoints(rig, host, 500);
  const TrackingStats t = report("line, realistic odometry", rig);
  CHECK(t.samples > 500);
  CHECK(t.max_estimate_mm <= kTrackEstimateMm);
  const double drift_bound = 30e-3 * 1000 * (rig.time_s() - start_s) + 100;
  CHECK(t.max_odometry_mm <= drift_bound);
  CHECK(t.max_true_mm <= kTrackEstimateMm + t.max_odometry_mm);
  check_flight_commands(rig, start_s);
  CHECK(rig.truth().phase == sim::FlightPhase::Landed);
}

TEST_CASE("line mission with drift-free odometry: true tracking error", "[fil]") {
  RigOptions o = options();
  o.drone.velocity_bias_walk_m_s = 0;  // white noise only: no bias, no yaw drift
  o.drone.yaw_drift_rad_s = 0;
  Rig rig(o);
  const Trajectory host = start(rig, {{ParamId::Shape, 1}, {ParamId::LineCycles, 2}});
  REQUIRE(until_done(rig, 60));
  const TrackingStats t = report("line, drift-free odometry", rig);
  CHECK(t.max_true_mm <= kTrackTrueMm);
  CHECK(t.max_estimate_mm <= kTrackEstimateMm);
  // The true path spans the line: 0 .. 1500 mm along the leader's y axis.
  double y_min = 1e9, y_max = -1e9, x_abs = 0;
  for (const auto& s : rig.statuses) {
    if (s.msg.state != msg::MissionState::Fly) continue;
    double x, y;
    rig.frame->to_firmware(s.truth.x_m, s.truth.y_m, &x, &y);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
    x_abs = std::max(x_abs, std::fabs(x));
  }
  INFO("true y span " << y_min << " .. " << y_max << " mm, |x| <= " << x_abs << " mm");
  CHECK(y_max - y_min == Approx(1500).margin(kTrackTrueMm));
  CHECK(x_abs <= kTrackTrueMm);
  check_setpoints(rig, host, 500);
}

TEST_CASE("circle mission: 2 m x 5, pattern facing the centre", "[fil]") {
  Rig rig(options());
  rig.sim().paint_stack();
  const Trajectory host = start(rig, {{ParamId::Shape, 2}});
  const double start_s = rig.time_s();
  REQUIRE(until_done(rig, 120));
  log_texts(rig);
  CHECK(fly_time(rig) == Approx(host.duration_us() * 1e-6).margin(0.15));
  check_setpoints(rig, host, 500);
  const TrackingStats t = report("circle", rig);
  CHECK(t.samples > 550);
  CHECK(t.max_estimate_mm <= kTrackEstimateMm);
  CHECK(t.max_true_mm <= kTrackEstimateMm + t.max_odometry_mm);
  CHECK(t.max_odometry_mm <= 30e-3 * 1000 * (rig.time_s() - start_s) + 100);
  CHECK(t.max_yaw_mrad <= kYawMrad);
  // The true leader: on the circle, facing away from its centre (the pattern on its back
  // faces it). Yaw in the firmware's frame: true yaw minus the reported yaw at start.
  double radius_err = 0, facing = 0;
  for (const auto& s : rig.statuses) {
    if (s.msg.state != msg::MissionState::Fly || s.msg.mission_time_ms.raw() < 3000) continue;
    double x, y;
    rig.frame->to_firmware(s.truth.x_m, s.truth.y_m, &x, &y);
    radius_err = std::max(radius_err, std::fabs(std::hypot(x + 1000, y) - 1000));
    const double radial = std::atan2(y, x + 1000);
    facing = std::max(
        facing, std::fabs(std::remainder(s.truth.yaw_rad - rig.frame->yaw0_rad - radial, 2 * kPi)));
  }
  const double yaw_drift = 0.0006 * (rig.time_s() - start_s) * 1000 + 10;  // mrad, model's gyro
  INFO("true radius error " << radius_err << " mm, true yaw off radial " << facing * 1000
                            << " mrad");
  CHECK(radius_err <= kTrackEstimateMm + t.max_odometry_mm);
  CHECK(facing * 1000 <= kYawMrad + yaw_drift);
  check_flight_commands(rig, start_s);
  // Memory: static RAM + stack high-water mark within 75 % of 2 KiB.
  const int ram = rig.sim().static_ram_end() - 0x100 + rig.sim().stack_high_water_bytes();
  std::printf("static RAM %d B + stack high-water %u B = %d B (%.1f %% of 2 KiB)\n",
              rig.sim().static_ram_end() - 0x100, rig.sim().stack_high_water_bytes(), ram,
              100.0 * ram / 2048);
  CHECK(ram <= 2048 * 3 / 4);
}

TEST_CASE("figure-eight mission at 50 Hz navdata", "[fil]") {
  Rig rig(options(50));
  const Trajectory host = start(rig, {{ParamId::Shape, 3}, {ParamId::EightRounds, 1}});
  REQUIRE(until_done(rig, 80));
  check_setpoints(rig, host, 500);
  const TrackingStats t = report("figure-eight, 50 Hz", rig);
  CHECK(t.max_estimate_mm <= kTrackEstimateMm);
  CHECK(t.max_true_mm <= kTrackEstimateMm + t.max_odometry_mm);
}

TEST_CASE("waypoint mission uploaded over the protocol", "[fil]") {
  Rig rig(options());
  rig.run(0.5);
  const std::vector<test::WaypointSpec> wps = {
      {1000, 0, 1000, 0, 0, 1000}, {1000, 1000, 1400, 1571, 300, 500}, {0, 0, 1000, 0, 600, 0}};
  for (const msg::Waypoint& w : test::waypoint_list(wps)) {
    rig.send(w);
    rig.run(0.05);
  }
  REQUIRE(rig.acks.size() == 3);
  for (const auto& a : rig.acks)
    CHECK(a.msg.status == msg::AckStatus::Ok);
  set_param(rig, ParamId::Shape, 4);
  rig.run(0.1);
  rig.start_mission();
  REQUIRE(until_done(rig, 80));
  const TrackingStats t = report("waypoints", rig);
  CHECK(t.max_estimate_mm <= kTrackEstimateMm);
  // It visited each waypoint (estimate within the tracking bound, while holding there).
  for (const test::WaypointSpec& w : wps) {
    double best = 1e9;
    for (const auto& s : rig.statuses)
      if (s.msg.state == msg::MissionState::Fly)
        best = std::min(best, std::hypot(s.msg.estimate_x_mm.raw() - w.x_mm,
                                         s.msg.estimate_y_mm.raw() - w.y_mm));
    CHECK(best <= kTrackEstimateMm);
  }
}

TEST_CASE("navdata loss: hover within 200 ms, land after 1 s, never fly on", "[fil][failsafe]") {
  Rig rig(options());
  start(rig, {{ParamId::Shape, 2}});
  REQUIRE(rig.run_until([&] { return rig.text_time("state fly").has_value(); }, 30));
  rig.run(5);
  rig.set_navdata(false);
  const double last_nav = rig.sent_navdata().back().t_s + 32 * 10 / 115200.0;  // last byte in
  rig.run(4);
  double first_hover = -1, first_land = -1;
  bool move_after_hover = false;
  for (const auto& c : rig.commands) {
    if (c.t_s < last_nav) continue;
    if (c.msg.mode == CommandMode::Hover && first_hover < 0) first_hover = c.t_s;
    if (c.msg.mode == CommandMode::Land && first_land < 0) first_land = c.t_s;
    if (first_hover >= 0 && c.msg.mode == CommandMode::Move) move_after_hover = true;
  }
  std::printf("navdata loss: hover %.1f ms and land %.1f ms after the last NavState\n",
              (first_hover - last_nav) * 1000, (first_land - last_nav) * 1000);
  // Staleness > 200 ms / > 1 s, seen on the firmware's 10 ms tick; the Command frame may
  // wait behind frames already in the UART queue (Heartbeat + TrajectoryStatus + Text,
  // 99 bytes = 8.6 ms) and takes 1.4 ms itself. Counted from the first NavState that did
  // not arrive (66.7 ms after the last), the hover comes within 160 ms.
  const double kTickS = 0.010, kQueueS = 0.0086 + 0.0014;
  CHECK(first_hover - last_nav > 0.200);
  CHECK(first_hover - last_nav <= 0.200 + kTickS + kQueueS);
  CHECK(first_hover - (last_nav + 1 / 15.0) <= 0.160);
  CHECK(first_land - last_nav > 1.000);
  CHECK(first_land - last_nav <= 1.000 + kTickS + kQueueS);
  CHECK_FALSE(move_after_hover);
  // Commands keep coming while the link is dead (the proxy must not time out).
  CHECK(rig.commands.back().t_s > rig.time_s() - 0.1);
  CHECK(rig.text_time("state fs-hover: nav-stale").has_value());
  CHECK(rig.text_time("state fs-land: nav-stale").has_value());
  // The drone lands; once navdata is back the firmware sees it and is done.
  rig.run(2);
  CHECK(rig.truth().phase == sim::FlightPhase::Landed);
  rig.set_navdata(true);
  REQUIRE(until_done(rig, 2));
  CHECK_FALSE(rig.commanded(CommandMode::TakeOff, last_nav));
}

TEST_CASE("navdata loss shorter than 1 s: hover, then the figure resumes", "[fil][failsafe]") {
  Rig rig(options());
  start(rig, {{ParamId::Shape, 1}, {ParamId::LineCycles, 1}});
  REQUIRE(rig.run_until([&] { return rig.text_time("state fly").has_value(); }, 30));
  rig.run(2);
  rig.set_navdata(false);
  rig.run(0.5);
  rig.set_navdata(true);
  REQUIRE(until_done(rig, 40));
  const auto s = states(rig);
  CHECK(std::count(s.begin(), s.end(), "fs-hover") == 1);
  CHECK(std::count(s.begin(), s.end(), "fly") == 2);  // resumed
  CHECK(std::count(s.begin(), s.end(), "fs-land") == 0);
  // The hover after the gap brakes through the identified 0.14 s tilt lag (was 0.10 s).
  CHECK(report("line with a 0.5 s navdata gap", rig).max_estimate_mm <= 2.5 * kTrackEstimateMm);
}

TEST_CASE("corrupted bytes on the line never produce a command the firmware did not intend",
          "[fil][robust]") {
  // 1. A clean mission, closed loop: its NavState stream is recorded.
  const Values figure = {{ParamId::Shape, 1}, {ParamId::LineCycles, 1}};
  std::vector<Rig::SentFrame> clean;
  {
    Rig rig(options());
    start(rig, figure);
    REQUIRE(until_done(rig, 40));
    rig.run(1.0);  // a few landed NavStates after done
    clean = rig.sent_navdata();
  }
  // 2. The same stream, open loop, with 20 % of the frames corrupted (bit flips, dropped,
  //    inserted and truncated bytes) and garbage between frames (random bytes with zeros,
  //    kernel console text). 3. The same stream with the corrupted frames left out.
  //    The firmware must answer both with exactly the same commands.
  std::mt19937 rng(20240607);
  std::vector<Rig::SentFrame> corrupted, intact_only;
  int n_corrupted = 0, n_garbage = 0;
  for (const Rig::SentFrame& f : clean) {
    Rig::SentFrame c = f;
    if (std::uniform_real_distribution<>(0, 1)(rng) < 0.2) {
      ++n_corrupted;
      switch (rng() % 4) {
        case 0:  // 1..3 flipped bits
          for (unsigned k = 0, n = 1 + rng() % 3; k < n; ++k)
            c.bytes[1 + rng() % (c.bytes.size() - 2)] ^= static_cast<uint8_t>(1u << (rng() % 8));
          break;
        case 1:  // a byte lost
          c.bytes.erase(c.bytes.begin() + 1 + rng() % (c.bytes.size() - 2));
          break;
        case 2:  // a byte inserted
          c.bytes.insert(c.bytes.begin() + 1 + rng() % (c.bytes.size() - 2),
                         static_cast<uint8_t>(rng()));
          break;
        default:  // truncated, no trailing delimiter
          c.bytes.resize(2 + rng() % (c.bytes.size() - 3));
          break;
      }
      c.intact = false;
    } else {
      intact_only.push_back(f);
    }
    if (rng() % 10 == 0) {  // garbage after the frame, within the 66 ms gap
      ++n_garbage;
      if (rng() % 2 == 0) {
        const std::string text = "[ 4711.0815] kernel: ttyPA0 overrun\r\n";
        c.bytes.insert(c.bytes.end(), text.begin(), text.end());
      } else {
        for (unsigned k = 0, n = 1 + rng() % 40; k < n; ++k)
          c.bytes.push_back(static_cast<uint8_t>(rng() % 4 == 0 ? 0 : rng()));
      }
    }
    corrupted.push_back(std::move(c));
  }
  auto replay = [&](std::vector<Rig::SentFrame> stream, std::vector<msg::Command>* cmds,
                    uint16_t* rx_errors) {
    Rig rig(options());
    rig.replay(std::move(stream));
    start(rig, figure);
    rig.run(clean.back().t_s + 1 - rig.time_s());
    for (const auto& c : rig.commands)
      cmds->push_back(c.msg);
    CHECK(rig.rx_errors() == 0);  // the firmware's own output stays well-formed
    CHECK(rig.text_time("state done").has_value());
    *rx_errors = rig.heartbeats.empty() ? 0 : rig.heartbeats.back().msg.rx_errors;
  };
  std::vector<msg::Command> with_garbage, reference;
  uint16_t err_garbage = 0, err_reference = 0;
  replay(corrupted, &with_garbage, &err_garbage);
  replay(intact_only, &reference, &err_reference);
  std::printf(
      "corruption: %d of %zu frames corrupted, %d garbage bursts; firmware rx_errors %u; "
      "%zu commands compared\n",
      n_corrupted, clean.size(), n_garbage, err_garbage, reference.size());
  CHECK(n_corrupted > 50);
  CHECK(err_garbage >= n_corrupted);
  CHECK(err_reference == 0);
  REQUIRE(with_garbage.size() == reference.size());
  size_t differ = 0;
  for (size_t i = 0; i < reference.size(); ++i) {
    const msg::Command &a = with_garbage[i], &b = reference[i];
    if (a.mode != b.mode || a.roll != b.roll || a.pitch != b.pitch || a.gaz != b.gaz ||
        a.yaw_rate != b.yaw_rate)
      ++differ;
  }
  CHECK(differ == 0);
}

TEST_CASE("parameters: get/set round trip, saved to EEPROM, survive a reset", "[fil][params]") {
  Rig rig(options());
  rig.run(0.3);
  for (uint8_t i = 0; i < kParamCount; ++i) {
    msg::ParamGet g;
    g.index = i;
    rig.send(g);
    rig.run(0.01);
  }
  REQUIRE(rig.param_values.size() == kParamCount);
  for (uint8_t i = 0; i < kParamCount; ++i) {
    CHECK(rig.param_values[i].msg.index == i);
    CHECK(rig.param_values[i].msg.value == Params::default_value(i));
    CHECK(rig.param_values[i].msg.count == kParamCount);
    CHECK(rig.param_values[i].msg.table_crc == kParamTableCrc);
  }
  set_param(rig, ParamId::CircleDiameterMm, 3000);
  set_param(rig, ParamId::AltitudeMm, 1500);
  set_param(rig, ParamId::SpeedMmS, 5000);  // out of range
  rig.run(0.05);
  REQUIRE(rig.param_values.size() == kParamCount + 3);
  CHECK(rig.param_values[kParamCount + 2].msg.status == msg::ParamStatus::OutOfRange);
  CHECK(rig.param_values[kParamCount + 2].msg.value == 500);
  msg::MissionControl save;
  save.action = msg::MissionAction::SaveParams;
  rig.send(save);
  rig.run(1.0);  // EEPROM writes take 3.4 ms per changed byte
  REQUIRE(!rig.acks.empty());
  CHECK(rig.acks.back().msg.status == msg::AckStatus::Ok);
  // The EEPROM holds exactly the host core's image (at offset 16).
  Params expect;
  expect.set(static_cast<uint8_t>(ParamId::CircleDiameterMm), 3000);
  expect.set(static_cast<uint8_t>(ParamId::AltitudeMm), 1500);
  std::vector<uint8_t> image(kParamImageSize);
  expect.to_image(image.data());
  const std::vector<uint8_t> ee = rig.sim().eeprom();
  CHECK(std::vector<uint8_t>(ee.begin() + 16, ee.begin() + 16 + kParamImageSize) == image);

  for (avrsim::ResetKind kind : {avrsim::ResetKind::External, avrsim::ResetKind::PowerOn}) {
    rig.sim().reset(kind);
    const double t0 = rig.time_s();
    rig.run(0.5);
    CHECK(rig.text_time("params: eeprom", t0).has_value());
    msg::ParamGet g;
    g.index = static_cast<uint8_t>(ParamId::CircleDiameterMm);
    rig.send(g);
    rig.run(0.05);
    CHECK(rig.param_values.back().msg.value == 3000);
  }
  // One flipped bit in the stored image: defaults, never garbage.
  std::vector<uint8_t> bad = rig.sim().eeprom();
  bad[16 + 4 + 2 * static_cast<int>(ParamId::AltitudeMm)] ^= 0x04;
  rig.sim().set_eeprom(bad);
  rig.sim().reset();
  const double t1 = rig.time_s();
  rig.run(0.5);
  CHECK(rig.text_time("params: defaults", t1).has_value());
  msg::ParamGet g;
  g.index = static_cast<uint8_t>(ParamId::AltitudeMm);
  rig.send(g);
  rig.run(0.05);
  CHECK(rig.param_values.back().msg.value == Params::default_value(g.index));
}

TEST_CASE("saving parameters is refused in flight", "[fil][params]") {
  Rig rig(options());
  start(rig, {{ParamId::Shape, 0}, {ParamId::HoverTimeS, 3}});
  REQUIRE(rig.run_until([&] { return rig.text_time("state fly").has_value(); }, 30));
  msg::MissionControl save;
  save.action = msg::MissionAction::SaveParams;
  rig.send(save);
  rig.run(0.1);
  CHECK(rig.acks.back().msg.status == msg::AckStatus::Rejected);
}

TEST_CASE("watchdog or brown-out reset in flight: hover, then land, never take off",
          "[fil][failsafe]") {
  for (avrsim::ResetKind kind : {avrsim::ResetKind::Watchdog, avrsim::ResetKind::BrownOut}) {
    const bool wdt = kind == avrsim::ResetKind::Watchdog;
    CAPTURE(wdt);
    Rig rig(options());
    start(rig, {{ParamId::Shape, 2}});
    REQUIRE(rig.run_until([&] { return rig.text_time("state fly").has_value(); }, 30));
    rig.run(4);
    REQUIRE(rig.truth().alt_m > 0.8);
    rig.sim().reset(kind);
    const double t_reset = rig.time_s();
    rig.run(8);
    log_texts(rig);
    CHECK(
        rig.text_time(wdt ? "boot: reset watchdog" : "boot: reset brown-out", t_reset).has_value());
    CHECK(rig.text_time("state fs-hover: reset", t_reset).has_value());
    std::vector<CommandMode> after;
    double first_hover = -1, first_land = -1;
    for (const auto& c : rig.commands) {
      if (c.t_s < t_reset) continue;
      if (after.empty() || after.back() != c.msg.mode) after.push_back(c.msg.mode);
      if (c.msg.mode == CommandMode::Hover && first_hover < 0) first_hover = c.t_s;
      if (c.msg.mode == CommandMode::Land && first_land < 0) first_land = c.t_s;
    }
    // Exactly: hover, then land.
    REQUIRE(after.size() == 2);
    CHECK(after[0] == CommandMode::Hover);
    CHECK(after[1] == CommandMode::Land);
    std::printf("%s reset in flight: hover after %.0f ms, land after %.0f ms\n",
                wdt ? "watchdog" : "brown-out", (first_hover - t_reset) * 1000,
                (first_land - t_reset) * 1000);
    CHECK(first_hover - t_reset <= 0.1);  // the next NavState after the reboot
    CHECK(first_land - first_hover == Approx(2.0).margin(0.1));  // failsafe_hover_ms
    CHECK(rig.truth().phase == sim::FlightPhase::Landed);
    CHECK(rig.text_time("state done", t_reset).has_value());
  }
}

TEST_CASE("ATmega644P image flies a hover mission", "[fil][644p]") {
  Rig rig(options(15, TANDEM_LEADER_ELF_644P));
  CHECK(rig.sim().mcu().rfind("atmega644", 0) == 0);  // simavr's 644P core calls itself atmega644
  start(rig, {{ParamId::Shape, 0}, {ParamId::HoverTimeS, 3}});
  REQUIRE(until_done(rig, 40));
  CHECK(rig.truth().phase == sim::FlightPhase::Landed);
  CHECK(report("hover on the 644P", rig).max_estimate_mm <= kTrackEstimateMm);
}
