#include <sys/resource.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "supervisor_parts.hpp"
#include "tandem/sitl/metrics.hpp"

namespace tandem::sitl::detail {

namespace {

using nlohmann::json;

json line_json(const LineCounters& c) {
  return {{"frames_sent", c.frames_sent},
          {"frames_delivered", c.frames_delivered},
          {"frames_rejected", c.frames_rejected},
          {"frames_forged", c.frames_forged},
          {"bits_flipped", c.bits_flipped}};
}

json link_json(const LinkCounters& l, double wall_s) {
  return {{"navstate", l.navstates},
          {"navstate_hz", wall_s > 0 ? double(l.navstates) / wall_s : 0},
          {"command", l.commands},
          {"command_hz", wall_s > 0 ? double(l.commands) / wall_s : 0},
          {"to_controller", line_json(l.to_drone_side)},
          {"to_proxy", line_json(l.to_proxy)}};
}

json table_json(const sim::ErrorTable& t) {
  json axes = json::array();
  for (const auto& a : t.axis)
    axes.push_back({{"rmse_cm", a.rmse_cm}, {"std_cm", a.std_cm}, {"max_cm", a.max_cm}});
  return {{"samples", t.samples}, {"axes", axes}};
}

std::string rmse(const sim::ErrorTable& t) {
  char b[96];
  std::snprintf(b, sizeof b, "%.2f / %.2f / %.2f cm (%zu frames)", t.axis[0].rmse_cm,
                t.axis[1].rmse_cm, t.axis[2].rmse_cm, t.samples);
  return b;
}

double self_cpu_s() {
  rusage ru{};
  ::getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

}  // namespace

void Run::report() {
  if (!scene_ || !avr_) return;
  const double wall = loop_end_s_;  // the flight, not the shutdown after it
  std::vector<SceneRow> rows = scene_->rows();
  // Frames after the flight (the follower landing on SIGTERM) are logged, not measured.
  std::vector<SceneRow> flight;
  for (const SceneRow& r : rows)
    if (r.t_s <= loop_end_s_) flight.push_back(r);
  {
    std::ofstream f(o_.out_dir + "/scene.csv");
    f << scene_csv_header();
    for (const SceneRow& r : rows)
      f << scene_csv_row(r);
  }
  SitlMetrics m;
  std::string metrics_error;
  try {
    m = compute_metrics(flight, read_file(o_.out_dir + "/follower.csv"), s_.metrics_skip_s);
  } catch (const std::exception& e) {
    metrics_error = e.what();
  }
  const SceneSnapshot sc = scene_->snapshot();
  const AvrSnapshot a = avr_->snapshot();
  json procs = json::array();
  std::string cpu_text;
  for (auto* c :
       {sim_[0].get(), sim_[1].get(), proxy_[0].get(), proxy_[1].get(), follower_.get()}) {
    procs.push_back({{"name", c->name()},
                     {"starts", c->starts()},
                     {"cpu_s", c->cpu_s()},
                     {"cpu_pct", 100 * c->cpu_s() / wall},
                     {"last_exit", c->last_exit()}});
    char b[96];
    std::snprintf(b, sizeof b, "%s %.1f %%, ", c->name().c_str(), 100 * c->cpu_s() / wall);
    cpu_text += b;
  }
  const double self = self_cpu_s();
  procs.push_back({{"name", "tandem sitl (supervisor: relays, simavr, scene)"},
                   {"cpu_s", self},
                   {"cpu_pct", 100 * self / wall}});
  procs.push_back({{"name", "  thread simavr (leader firmware)"},
                   {"cpu_s", a.cpu_s},
                   {"cpu_pct", 100 * a.cpu_s / wall}});
  procs.push_back({{"name", "  thread scene (renderer)"},
                   {"cpu_s", sc.cpu_s},
                   {"cpu_pct", 100 * sc.cpu_s / wall}});
  json faults = json::array();
  for (const Observation& ob : observations_)
    faults.push_back({{"t_s", ob.t_s}, {"fault", ob.fault}, {"observed", ob.detail}});
  json relays = json::array();
  for (int i = 0; i < 2; ++i)
    if (nav_relay_[i])
      relays.push_back({{"drone", i == 0 ? "leader" : "follower"},
                        {"navdata_seen", nav_relay_[i]->impairment()->seen()},
                        {"navdata_dropped", nav_relay_[i]->impairment()->dropped()},
                        {"navdata_reordered", nav_relay_[i]->impairment()->reordered()}});
  const json j = {
      {"scenario", s_.name},
      {"duration_s", o_.duration_s},
      {"wall_s", wall},
      {"failure", failure_reported_},
      {"follower_binary", o_.bin.follower_armhf ? "armhf under qemu-arm -cpu cortex-a8" : "host"},
      {"metrics_error", metrics_error},
      {"paper", table_json(m.paper)},
      {"truth", table_json(m.truth)},
      {"followed", m.followed},
      {"window_open_s", m.window_open_s},
      {"frames",
       {{"rendered", m.frames_rendered},
        {"processed", m.frames_processed},
        {"matched", m.frames_matched},
        {"in_window", m.frames_in_window},
        {"pose_in_window", m.frames_pose_in_window},
        {"pose_in_window_pct", m.pose_in_window_pct()}}},
      {"scene",
       {{"frames_written", sc.frames},
        {"drops", sc.drops},
        {"full_frames", sc.full_frames},
        {"render_ms_mean", sc.frames ? sc.render_ms_sum / double(sc.frames) : 0},
        {"render_ms_max", sc.render_ms_max},
        {"truth_lost", sc.truth_lost},
        {"error", sc.error}}},
      {"leader_link", link_json(a.link, wall)},
      {"follower_link", link_json(follower_link(), wall)},
      {"leader_firmware",
       {{"mission_state", a.mission_state},
        {"started", a.started},
        {"mission_transitions", a.transitions},
        {"console_noise_bytes", a.noise_bytes},
        {"lag_max_ms", a.lag_max_ms}}},
      {"navdata_relays", relays},
      {"processes", procs},
      {"faults", faults}};
  std::ofstream(o_.out_dir + "/result.json") << j.dump(2) << "\n";
  if (o_.quiet) return;
  std::cerr << "tandem sitl: " << s_.name << " " << wall << " s: followed "
            << (m.followed ? "yes" : "no") << ", pose in " << m.pose_in_window_pct() << " % of "
            << m.frames_in_window
            << " window frames\n  RMSE x / y / z, estimate - setpoint: " << rmse(m.paper)
            << "\n  truth - setpoint: " << rmse(m.truth) << "\n  scene: " << sc.frames
            << " frames, " << sc.drops << " dropped; CPU " << cpu_text << "supervisor "
            << 100 * self / wall << " %\n  files: " << o_.out_dir << "/{result.json,scene.csv,"
            << "follower.csv,faults.csv,*.log}\n";
}

}  // namespace tandem::sitl::detail
