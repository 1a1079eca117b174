// The scenario loader: layering (environment < scenario < --set), strict keys and units,
// values in range, every shipped scenario loads.
#include <catch2/catch.hpp>

#include "tandem/sim/scenario.hpp"

using namespace tandem::sim;

namespace {
Scenario from(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  FlatYaml f = flatten_yaml(yaml, "test.yaml");
  for (const auto& s : sets)
    apply_override(s, &f);
  return scenario_from_flat(f);
}
}  // namespace

TEST_CASE("every shipped scenario loads on both environments", "[sim][scenario]") {
  for (const char* name : {"pose", "hover", "line", "circle", "figure-eight"}) {
    INFO(name);
    const Scenario s = load_scenario(name, TANDEM_SIM_SCENARIO_DIR, {});
    CHECK(s.name == name);
    CHECK(s.environment == "reference");
    CHECK(s.at_delay_ms > 0);
    const Scenario i = load_scenario(name, TANDEM_SIM_SCENARIO_DIR, {"environment=ideal"});
    CHECK(i.environment == "ideal");
    CHECK(i.at_delay_ms == 0);
    CHECK(i.read_noise_dn8 == 0);
    CHECK_FALSE(i.photon_noise);
    CHECK(i.velocity_noise_m_s == 0);
    CHECK(i.gust_sd_m_s == 0);
  }
  const Scenario p = load_scenario("pose", TANDEM_SIM_SCENARIO_DIR, {"duration_s=60", "seed=7"});
  CHECK(p.duration_s == 60);
  CHECK(p.seed == 7);
  CHECK(p.table == PaperTable::PoseI);
  CHECK(p.leader_mode == LeaderMode::Fixed);
}

TEST_CASE("scenario keys are strict: unknown keys, units, values", "[sim][scenario]") {
  const Scenario s = from("duration_s: 12\nlatency:\n  at_ms: 80\nleader:\n  shape: circle\n",
                          {"latency.at_ms=20"});
  CHECK(s.duration_s == 12);
  CHECK(s.at_delay_ms == 20);  // --set wins
  CHECK(s.shape == LeaderShape::Circle);
  auto fails = [](const std::string& yaml, const std::string& what) {
    try {
      from(yaml);
      FAIL("accepted: " << yaml);
    } catch (const ScenarioError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(what) != std::string::npos);
    }
  };
  fails("duration_min: 5\n", "unknown key 'duration_min' (did you mean 'duration_s'?");
  fails("latency:\n  at_s: 0.05\n", "did you mean 'latency.at_ms'?");
  fails("latency:\n  at_ms: 50 ms\n", "key 'latency.at_ms': expected a plain number");
  fails("latency:\n  at_ms: -5\n", "outside [0, 1000]");
  fails("leader:\n  shape: square\n", "'square' is not one of hover, line, circle, figure-eight");
  fails("camera:\n  photon_noise: maybe\n", "expected true or false");
  fails("typo: 1\n", "unknown key 'typo'");
  fails("leader: [1, 2]\n", "not a list");
  CHECK_THROWS_AS(flatten_yaml("a: [", "x.yaml"), ScenarioError);
  FlatYaml f;
  CHECK_THROWS_AS(apply_override("no-equals", &f), ScenarioError);
  CHECK_THROWS_AS(load_scenario("no-such-scenario", TANDEM_SIM_SCENARIO_DIR, {}), ScenarioError);
}

// Found by the scenario fuzz target (tests/fuzz): a non-scalar key escaped as yaml-cpp's
// bad-conversion exception, and a self-referencing alias recursed until the stack
// overflowed.
TEST_CASE("scenario: non-name keys and alias loops or blow-ups are errors, not crashes",
          "[sim][scenario]") {
  auto error_of = [](const std::string& yaml) -> std::string {
    try {
      flatten_yaml(yaml, "x.yaml");
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(error_of("{[1]: 2}") == "x.yaml: top level: a key must be a plain name");
  CHECK(error_of("leader: {? {a: 1} : 2}") == "x.yaml: key 'leader': a key must be a plain name");
  CHECK(error_of("a: &x {b: *x}").find("nested deeper than 16") != std::string::npos);
  // 10 aliases of 10 aliases of ... one value: 10^6 keys from a few hundred bytes.
  std::string yaml = "a0: &a0 1\n";
  for (int level = 1; level <= 6; ++level) {
    yaml += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " {";
    for (int i = 0; i < 10; ++i)
      yaml += (i ? ", k" : "k") + std::to_string(i) + ": *a" + std::to_string(level - 1);
    yaml += "}\n";
  }
  CHECK(error_of(yaml) == "x.yaml: more than 10000 keys (aliases?)");
}
