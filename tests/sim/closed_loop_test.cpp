// Short closed-loop runs of every scenario (a few simulated seconds each, reference
// environment): the loop stays stable, the follower follows and keeps the markers in
// view; the same seed gives a byte-identical log, another seed a different one.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "tandem/sim/closed_loop.hpp"

using namespace tandem;
using namespace tandem::sim;

namespace {

RunResult run(const std::string& name, std::vector<std::string> sets) {
  SimOptions o;
  o.scenario = load_scenario(name, TANDEM_SIM_SCENARIO_DIR, sets);
  o.leader_elf = TANDEM_LEADER_ELF;
  o.follower = follower_config_for(o.scenario, TANDEM_SOURCE_DIR);
  Simulation s(o);
  return s.run();
}

void check_stable(const RunResult& r, double max_error_m) {
  INFO(r.scenario.name << ": " << r.frames << " frames, " << r.frames_in_window
                       << " in the window, " << r.frames_ok_in_window
                       << " with a pose; worst |truth - setpoint| " << r.max_true_distance_error_m
                       << " m");
  CHECK(r.follower_followed);
  REQUIRE(r.frames_in_window > 60);
  // The markers stay in view: a pose in nearly every frame of the window.
  CHECK(r.frames_ok_in_window >= 0.95 * r.frames_in_window);
  CHECK(r.max_true_distance_error_m < max_error_m);
  // Gravity from NavState (the default) reaches the pose step in nearly every frame, and
  // it is the scene's: model -> navdata -> proxy -> NavState -> camera keep their signs
  // (a sign slip doubles the tilt: degrees on average); the worst frames are the
  // navdata's delay while the attitude turns fast.
  size_t imu_frames = 0;
  double sum_deg = 0, worst_deg = 0;
  for (const auto& row : r.rows) {
    REQUIRE(std::isfinite(row.true_m.norm()));
    if (row.imu_gravity_error_deg < 0) continue;  // no NavState gravity for this frame
    ++imu_frames;
    sum_deg += row.imu_gravity_error_deg;
    worst_deg = std::max(worst_deg, row.imu_gravity_error_deg);
  }
  const double mean_deg = sum_deg / double(std::max<size_t>(1, imu_frames));
  INFO("IMU gravity in " << imu_frames << " frames, mean error " << mean_deg << " deg, worst "
                         << worst_deg << " deg");
  CHECK(imu_frames >= 0.95 * r.frames);
  CHECK(mean_deg < 0.5);
  CHECK(worst_deg < 4.0);
}

}  // namespace

TEST_CASE("pose (fixed pattern), 12 s: stable, markers in view", "[sim][loop]") {
  const RunResult r = run("pose", {"duration_s=12"});
  check_stable(r, 0.3);
  CHECK(r.paper.axis[0].rmse_cm < 5);  // estimate vs truth
  CHECK(r.region_frames > r.frames / 2);
}

#if TANDEM_HAVE_LEADER_ELF
static std::string log_of(const RunResult& r) {
  std::string out = log_csv_header();
  for (const auto& row : r.rows)
    append_log_csv(row, &out);
  return out;
}

// The firmware leader: short settle so the figure starts within the run.
static const std::vector<std::string> kShort = {"leader.settle_s=2", "follower.start_s=0.5"};

TEST_CASE("hover, line, circle, figure-eight, 16 s each: stable, markers in view", "[sim][loop]") {
  for (const char* name : {"hover", "line", "circle", "figure-eight"}) {
    std::vector<std::string> sets = kShort;
    sets.push_back("duration_s=16");
    const RunResult r = run(name, sets);
    check_stable(r, 0.8);
  }
}

TEST_CASE("the improved controller on the circle, 16 s: stable", "[sim][loop]") {
  std::vector<std::string> sets = kShort;
  sets.insert(sets.end(), {"duration_s=16", "follower.controller=improved"});
  check_stable(run("circle", sets), 0.8);
}

TEST_CASE("same seed gives the same log, another seed another log", "[sim][loop][determinism]") {
  std::vector<std::string> sets = kShort;
  sets.insert(sets.end(), {"duration_s=8", "seed=3"});
  const std::string a = log_of(run("line", sets)), b = log_of(run("line", sets));
  CHECK(a.size() > 1000);
  CHECK(a == b);
  sets.back() = "seed=4";
  CHECK(log_of(run("line", sets)) != a);
}
#endif
