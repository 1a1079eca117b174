// The errors of a SITL run, computed as `tandem sim` computes them (pure): the scene's
// truth per rendered frame joined by capture time with the follower program's own CSV.
// The window opens at the first frame the follower follows (Follow or Lost) while the
// leader flies its figure, plus `skip_s`, and counts frames while the leader flies it.
#pragma once

#include <stdint.h>

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "tandem/sim/metrics.hpp"

namespace tandem::sitl {

// One rendered frame, as the scene logs it (scene.csv).
struct SceneRow {
  uint64_t capture_us = 0;                           // CLOCK_MONOTONIC, as sent in the frame header
  double t_s = 0;                                    // run time
  Eigen::Vector3d true_m = Eigen::Vector3d::Zero();  // follower in the pattern frame
  bool leader_flying_figure = false;
  bool occluded = false;
  bool full_frame = false;
};

std::string scene_csv_header();
std::string scene_csv_row(const SceneRow& r);

struct SitlMetrics {
  sim::ErrorTable paper;  // vision estimate - setpoint
  sim::ErrorTable truth;  // truth - setpoint
  size_t frames_rendered = 0, frames_processed = 0, frames_matched = 0;
  size_t frames_in_window = 0, frames_pose_in_window = 0;
  double window_open_s = -1;  // run time; -1: never opened
  bool followed = false;      // the follower reached Follow
  double pose_in_window_pct() const {
    return frames_in_window ? 100.0 * double(frames_pose_in_window) / double(frames_in_window) : 0;
  }
};

// `follower_csv`: the follower program's log (follower::csv_header() columns). Throws
// std::invalid_argument naming a missing column.
SitlMetrics compute_metrics(const std::vector<SceneRow>& scene, const std::string& follower_csv,
                            double skip_s);

// The follower CSV as columns by header name (a minimal reader for its plain cells).
struct CsvTable {
  std::map<std::string, size_t> column;
  std::vector<std::vector<std::string>> rows;
  size_t col(const std::string& name) const;
};
CsvTable parse_csv(const std::string& text);

}  // namespace tandem::sitl
