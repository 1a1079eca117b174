// `tandem sim` as a program: a bad scenario is a usage error (exit 2, one line naming
// the key), and a short run writes its table, result, logs.
#include <catch2/catch.hpp>
#include <fstream>

#include "../support/cli_run.hpp"

using tandem::test::CliSandbox;

TEST_CASE("tandem sim rejects bad scenarios with exit 2 and a clear message", "[sim][cli]") {
  const CliSandbox cli(TANDEM_BIN, "sim-cli");
  const auto dir = cli.fresh_dir("yaml");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  auto r = cli.run("sim " + write("a.yaml", "environment: none\nduration_min: 3\n"));
  CHECK(r.status == 2);
  CHECK(r.err.find("unknown key 'duration_min' (did you mean 'duration_s'?") != std::string::npos);
  r = cli.run("sim " + write("b.yaml", "environment: none\nlatency:\n  at_ms: 50ms\n"));
  CHECK(r.status == 2);
  CHECK(r.err.find("key 'latency.at_ms': expected a plain number") != std::string::npos);
  r = cli.run("sim pose --set camera.frame_rate=60");
  CHECK(r.status == 2);
  CHECK(r.err.find("unknown key 'camera.frame_rate'") != std::string::npos);
  r = cli.run("sim no-such-scenario");
  CHECK(r.status == 2);
  r = cli.run("sim pose --seeds 5..1");
  CHECK(r.status == 2);
}

TEST_CASE("tandem sim pose: a short run writes table, result and logs", "[sim][cli]") {
  const CliSandbox cli(TANDEM_BIN, "sim-cli-run");
  const auto out = cli.fresh_dir("run");
  const auto r = cli.run("sim pose --quiet --set duration_s=8 --out " + out.string());
  REQUIRE(r.status == 0);
  for (const char* f : {"log.csv", "follower.csv", "result.json", "table.csv", "table.txt"})
    CHECK(std::filesystem::exists(out / f));
  std::ifstream t(out / "table.txt");
  std::string first;
  std::getline(t, first);
  CHECK(first.find("Table I") == 0);
}
