// Results as the user sees them: the paper-format table beside the paper's numbers,
// JSON/CSV of one run, and the aggregate over seeds (mean +- 95 % interval per cell).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tandem/sim/closed_loop.hpp"

namespace tandem::sim {

// The 18 cells of one run: {paper, truth} x {rmse, std, max} x {x, y, z}, cm; with a
// flying leader the same 18 for its own tracking: {truth, odometry} vs its setpoint.
struct Cells {
  std::array<double, 18> v{};
  std::array<double, 18> leader{};
  bool has_leader = false;
  size_t frames_in_window = 0, frames_ok_in_window = 0;
};
Cells cells_of(const RunResult& r);
std::string result_json(const RunResult& r);
Cells cells_from_json(const std::string& json_text);  // throws std::invalid_argument
std::string table_csv(const RunResult& r);

// Text table. `label` names the run (e.g. "seed 1" or "10 seeds"); with more than one
// run of cells, each cell is the mean and, when ci is set, +- its 95 % half-interval.
std::string format_table(const Scenario& s, const std::string& label,
                         const std::vector<Cells>& runs);

}  // namespace tandem::sim
