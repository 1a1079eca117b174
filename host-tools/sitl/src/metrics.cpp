#include "tandem/sitl/metrics.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace tandem::sitl {

std::string scene_csv_header() {
  return "t_s,capture_us,true_x_m,true_y_m,true_z_m,leader_flying_figure,occluded,full_frame\n";
}

std::string scene_csv_row(const SceneRow& r) {
  char b[200];
  std::snprintf(b, sizeof b, "%.4f,%llu,%.4f,%.4f,%.4f,%d,%d,%d\n", r.t_s,
                static_cast<unsigned long long>(r.capture_us), r.true_m.x(), r.true_m.y(),
                r.true_m.z(), r.leader_flying_figure ? 1 : 0, r.occluded ? 1 : 0,
                r.full_frame ? 1 : 0);
  return b;
}

size_t CsvTable::col(const std::string& name) const {
  const auto it = column.find(name);
  if (it == column.end()) throw std::invalid_argument("follower CSV: no column '" + name + "'");
  return it->second;
}

CsvTable parse_csv(const std::string& text) {
  CsvTable t;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ','))
      cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (header) {
      for (size_t i = 0; i < cells.size(); ++i)
        t.column[cells[i]] = i;
      header = false;
    } else if (cells.size() == t.column.size()) {  // a torn last line is skipped
      t.rows.push_back(std::move(cells));
    }
  }
  return t;
}

SitlMetrics compute_metrics(const std::vector<SceneRow>& scene, const std::string& follower_csv,
                            double skip_s) {
  SitlMetrics m;
  m.frames_rendered = scene.size();
  std::unordered_map<uint64_t, const SceneRow*> by_capture;
  for (const SceneRow& r : scene)
    by_capture[r.capture_us] = &r;
  const CsvTable csv = parse_csv(follower_csv);
  const size_t c_time = csv.col("time_s"), c_pose = csv.col("pose_valid"),
               c_state = csv.col("state"), c_raw = csv.col("raw_x_m"),
               c_sp = csv.col("setpoint_x_m");
  sim::ErrorAccumulator paper, truth;
  bool open = false;
  for (const auto& row : csv.rows) {
    ++m.frames_processed;
    const uint64_t cap = uint64_t(std::llround(std::stod(row[c_time]) * 1e6));
    const auto it = by_capture.find(cap);
    if (it == by_capture.end()) continue;
    ++m.frames_matched;
    const SceneRow& s = *it->second;
    const std::string& state = row[c_state];
    if (state == "Follow") m.followed = true;
    if (!open && (state == "Follow" || state == "Lost") && s.leader_flying_figure) {
      open = true;
      m.window_open_s = s.t_s;
    }
    if (!open || s.t_s < m.window_open_s + skip_s || !s.leader_flying_figure) continue;
    ++m.frames_in_window;
    const Eigen::Vector3d sp(std::stod(row[c_sp]), std::stod(row[c_sp + 1]),
                             std::stod(row[c_sp + 2]));
    const Eigen::Vector3d te = s.true_m - sp;
    truth.add(te.x(), te.y(), te.z());
    if (row[c_pose] != "1") continue;
    ++m.frames_pose_in_window;
    const Eigen::Vector3d est(std::stod(row[c_raw]), std::stod(row[c_raw + 1]),
                              std::stod(row[c_raw + 2]));
    const Eigen::Vector3d e = est - sp;
    paper.add(e.x(), e.y(), e.z());
  }
  m.paper = paper.table();
  m.truth = truth.table();
  return m;
}

}  // namespace tandem::sitl
