// The leader's own tracking in the simulation's report: per-axis statistics of the
// firmware's true position and odometry against its setpoint, in result.json, table.csv
// and the printed table, aggregated over seeds like the follower's cells.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "tandem/sim/metrics.hpp"
#include "tandem/sim/report.hpp"

using namespace tandem;
using namespace tandem::sim;

namespace {
leader_fil::TrackingSample sample(double true_y_mm, double est_y_mm, double true_alt_mm) {
  leader_fil::TrackingSample s;
  s.setpoint_mm[1] = 1000;
  s.setpoint_mm[2] = 1200;
  s.true_mm[1] = 1000 + true_y_mm;
  s.true_mm[2] = true_alt_mm;
  s.estimate_mm[1] = 1000 + est_y_mm;
  s.estimate_mm[2] = 1200;
  return s;
}
}  // namespace

TEST_CASE("leader tracking: per-axis RMSE, std and max of truth and odometry vs setpoint",
          "[sim][report]") {
  // y: truth +30 / -10 mm, odometry +20 / +20 mm; height: truth 1210 / 1190 mm.
  const LeaderTracking t = leader_tracking({sample(30, 20, 1210), sample(-10, 20, 1190)});
  REQUIRE(t.truth.samples == 2);
  CHECK(t.truth.axis[0].rmse_cm == 0);
  CHECK(t.truth.axis[1].rmse_cm == Approx(std::sqrt((9.0 + 1.0) / 2)));
  CHECK(t.truth.axis[1].std_cm == Approx(2.0));
  CHECK(t.truth.axis[1].max_cm == Approx(3.0));
  CHECK(t.truth.axis[2].rmse_cm == Approx(1.0));
  CHECK(t.odometry.axis[1].rmse_cm == Approx(2.0));
  CHECK(t.odometry.axis[1].std_cm == Approx(0).margin(1e-9));
  CHECK(leader_tracking({}).truth.samples == 0);
}

TEST_CASE("leader tracking: in result.json, table.csv and the table, only when the leader flew",
          "[sim][report]") {
  RunResult r;
  r.scenario.name = "line";
  r.scenario.table = PaperTable::LineIII;
  Cells c = cells_from_json(result_json(r));
  CHECK_FALSE(c.has_leader);
  CHECK(format_table(r.scenario, "seed 1", {c}).find("leader") == std::string::npos);
  CHECK(table_csv(r).find("leader") == std::string::npos);

  r.leader = leader_tracking({sample(30, 20, 1210), sample(-10, 20, 1190)});
  c = cells_from_json(result_json(r));
  REQUIRE(c.has_leader);
  CHECK(c.leader[0 * 9 + 0 + 1] == Approx(std::sqrt(5.0)));  // truth, RMSE, y
  CHECK(c.leader[1 * 9 + 6 + 1] == Approx(2.0));             // odometry, max, y
  const std::string two = format_table(r.scenario, "2 seeds", {c, c});
  CHECK(two.find("leader: truth vs setpoint") != std::string::npos);
  CHECK(two.find("leader: odometry vs sp") != std::string::npos);
  CHECK(table_csv(r).find("leader_odometry_vs_setpoint,y,2.000,0.000,2.000,\n") !=
        std::string::npos);
}
