#include "tandem/sim/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace tandem::sim {

namespace {
const char* kAxes[3] = {"x", "y", "z"};

nlohmann::json table_json(const ErrorTable& t) {
  nlohmann::json j;
  j["samples"] = t.samples;
  for (int i = 0; i < 3; ++i)
    j[kAxes[i]] = {{"rmse_cm", t.axis[size_t(i)].rmse_cm},
                   {"std_cm", t.axis[size_t(i)].std_cm},
                   {"max_cm", t.axis[size_t(i)].max_cm}};
  return j;
}

const char* kStats[3] = {"rmse_cm", "std_cm", "max_cm"};

// Two tables as 18 cells: {a, b} x {rmse, std, max} x {x, y, z}.
std::array<double, 18> cells_of_tables(const ErrorTable& a, const ErrorTable& b) {
  std::array<double, 18> v{};
  const ErrorTable* t[2] = {&a, &b};
  for (size_t k = 0; k < 2; ++k)
    for (size_t i = 0; i < 3; ++i) {
      v[k * 9 + 0 + i] = t[k]->axis[i].rmse_cm;
      v[k * 9 + 3 + i] = t[k]->axis[i].std_cm;
      v[k * 9 + 6 + i] = t[k]->axis[i].max_cm;
    }
  return v;
}

std::array<double, 18> cells_from_tables(const nlohmann::json& j, const char* a, const char* b) {
  std::array<double, 18> v{};
  const char* tables[2] = {a, b};
  for (size_t k = 0; k < 2; ++k)
    for (size_t s = 0; s < 3; ++s)
      for (size_t i = 0; i < 3; ++i)
        v[k * 9 + s * 3 + i] = j.at(tables[k]).at(kAxes[i]).at(kStats[s]).get<double>();
  return v;
}

// Two-sided 95 % Student t quantile for n - 1 degrees of freedom.
double t95(size_t n) {
  static const double t[] = {0,    12.71, 4.30, 3.18, 2.78, 2.57, 2.45, 2.36, 2.31, 2.26,
                             2.23, 2.20,  2.18, 2.16, 2.14, 2.13, 2.12, 2.11, 2.10, 2.09};
  const size_t dof = n - 1;
  return dof < 20 ? t[dof] : 1.96 + 2.5 / double(dof);
}

std::string cell(const std::vector<Cells>& runs, size_t k, bool leader) {
  double sum = 0, sum2 = 0;
  for (const Cells& c : runs) {
    const double x = leader ? c.leader[k] : c.v[k];
    sum += x;
    sum2 += x * x;
  }
  const double n = double(runs.size()), mean = sum / n;
  char b[48];
  if (runs.size() < 2) {
    std::snprintf(b, sizeof b, "%7.2f", mean);
  } else {
    const double sd = std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1)));
    std::snprintf(b, sizeof b, "%6.2f+-%-5.2f", mean, t95(runs.size()) * sd / std::sqrt(n));
  }
  return b;
}
// One table row: `label`, then the 9 cells of block k (rmse, std, max x 3 axes).
std::string row(const std::vector<Cells>& runs, const char* label, size_t k, bool leader, int w) {
  std::string out = std::string(label) + std::string(26 - std::string(label).size() + 1, ' ');
  for (size_t j = 0; j < 9; ++j) {
    const std::string c = cell(runs, k * 9 + j, leader);
    out += std::string(size_t(w) > c.size() ? size_t(w) - c.size() : 0, ' ') + c;
    out += (j == 2 || j == 5) ? " | " : (j == 8 ? "\n" : " ");
  }
  return out;
}
}  // namespace

Cells cells_of(const RunResult& r) {
  Cells c;
  c.v = cells_of_tables(r.paper, r.truth);
  c.has_leader = r.leader.truth.samples != 0;
  if (c.has_leader) c.leader = cells_of_tables(r.leader.truth, r.leader.odometry);
  c.frames_in_window = r.frames_in_window;
  c.frames_ok_in_window = r.frames_ok_in_window;
  return c;
}

std::string result_json(const RunResult& r) {
  nlohmann::json j;
  j["scenario"] = r.scenario.name;
  j["environment"] = r.scenario.environment;
  j["controller"] = r.scenario.controller;
  j["seed"] = r.scenario.seed;
  j["table"] = to_string(r.scenario.table);
  j["simulated_s"] = r.simulated_s;
  j["frames"] = r.frames;
  j["frames_with_pose"] = r.frames_ok;
  j["frames_in_window"] = r.frames_in_window;
  j["frames_with_pose_in_window"] = r.frames_ok_in_window;
  j["region_frames"] = r.region_frames;
  j["region_rerendered"] = r.region_redone;
  j["follower_followed"] = r.follower_followed;
  j["leader_done"] = r.leader_done;
  j["max_true_distance_error_m"] = r.max_true_distance_error_m;
  j["estimate_vs_setpoint"] = table_json(r.paper);
  j["truth_vs_setpoint"] = table_json(r.truth);
  if (r.leader.truth.samples != 0) {
    j["leader_truth_vs_setpoint"] = table_json(r.leader.truth);
    j["leader_odometry_vs_setpoint"] = table_json(r.leader.odometry);
  }
  if (has_paper(r.scenario.table)) {
    const auto p = paper_rmse_cm(r.scenario.table);
    j["paper_rmse_cm"] = {{"x", p[0]}, {"y", p[1]}, {"z", p[2]}};
  }
  return j.dump(2) + "\n";
}

Cells cells_from_json(const std::string& text) {
  Cells c;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    c.v = cells_from_tables(j, "estimate_vs_setpoint", "truth_vs_setpoint");
    c.has_leader = j.contains("leader_truth_vs_setpoint");
    if (c.has_leader)
      c.leader = cells_from_tables(j, "leader_truth_vs_setpoint", "leader_odometry_vs_setpoint");
    c.frames_in_window = j.at("frames_in_window").get<size_t>();
    c.frames_ok_in_window = j.at("frames_with_pose_in_window").get<size_t>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("result JSON: ") + e.what());
  }
  return c;
}

std::string table_csv(const RunResult& r) {
  std::string out = "row,axis,rmse_cm,std_cm,max_cm,paper_rmse_cm\n";
  const auto p = paper_rmse_cm(r.scenario.table);
  const bool leader = r.leader.truth.samples != 0;
  const ErrorTable* t[4] = {&r.paper, &r.truth, &r.leader.truth, &r.leader.odometry};
  const char* names[4] = {"estimate_vs_setpoint", "truth_vs_setpoint", "leader_truth_vs_setpoint",
                          "leader_odometry_vs_setpoint"};
  char b[160];
  for (size_t k = 0; k < (leader ? 4u : 2u); ++k)
    for (size_t i = 0; i < 3; ++i) {
      std::snprintf(b, sizeof b, "%s,%s,%.3f,%.3f,%.3f,%s\n", names[k], kAxes[i],
                    t[k]->axis[i].rmse_cm, t[k]->axis[i].std_cm, t[k]->axis[i].max_cm,
                    has_paper(r.scenario.table) && k < 2 ? std::to_string(p[i]).c_str() : "");
      out += b;
    }
  return out;
}

std::string format_table(const Scenario& s, const std::string& label,
                         const std::vector<Cells>& runs) {
  if (runs.empty()) return "";
  std::string out;
  char b[256];
  const bool pose = s.table == PaperTable::PoseI;
  std::snprintf(b, sizeof b, "Table %s  %s (%s, %s controller, %s)  [cm]\n", to_string(s.table),
                s.name.c_str(), s.environment.c_str(), s.controller.c_str(), label.c_str());
  out += b;
  const bool many = runs.size() > 1;
  const int w = many ? 13 : 7;
  std::snprintf(b, sizeof b, "%-26s %*s %*s %*s | %*s %*s %*s | %*s %*s %*s\n", "", w, "RMSE x", w,
                "y", w, "z", w, "std x", w, "y", w, "z", w, "max x", w, "y", w, "z");
  out += b;
  if (has_paper(s.table)) {
    const auto p = paper_rmse_cm(s.table);
    std::snprintf(b, sizeof b, "%-26s %*.2f %*.2f %*.2f | %*s %*s %*s | %*s %*s %*s\n",
                  "paper (RMSE only)", w, p[0], w, p[1], w, p[2], w, "-", w, "-", w, "-", w, "-", w,
                  "-", w, "-");
    out += b;
  }
  const char* rows[2] = {pose ? "sim: estimate vs truth" : "sim: estimate vs setpoint",
                         pose ? "" : "sim: truth vs setpoint"};
  for (size_t k = 0; k < (pose ? 1u : 2u); ++k)
    out += row(runs, rows[k], k, false, w);
  // The leader's own tracking (world frame of its mission start), when it flew a figure.
  if (std::all_of(runs.begin(), runs.end(), [](const Cells& c) { return c.has_leader; })) {
    out += row(runs, "leader: truth vs setpoint", 0, true, w);
    out += row(runs, "leader: odometry vs sp", 1, true, w);
  }
  size_t in = 0, ok = 0;
  for (const Cells& c : runs) {
    in += c.frames_in_window;
    ok += c.frames_ok_in_window;
  }
  std::snprintf(b, sizeof b, "  %zu frames measured, %.1f %% with a pose\n", in,
                in ? 100.0 * ok / in : 0.0);
  out += b;
  return out;
}

}  // namespace tandem::sim
