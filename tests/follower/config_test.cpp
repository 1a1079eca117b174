// follower.yaml: the shipped file, and the strict parser's one-line errors.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "tandem/follower/follower_config.hpp"

using namespace tandem::follower;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    parse_follower_yaml(yaml, "f.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("config: the shipped follower.yaml parses and equals the compiled defaults",
          "[follower][config]") {
  std::ifstream in(TANDEM_FOLLOWER_YAML);
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  const FollowerConfig c = parse_follower_yaml(ss.str(), TANDEM_FOLLOWER_YAML);
  const FollowerConfig d;
  auto same = [](const PidGains& a, const PidGains& b) {
    return a.kp == b.kp && a.ki == b.ki && a.kd == b.kd && a.integral_limit == b.integral_limit &&
           a.output_limit == b.output_limit;
  };
  CHECK(same(c.controller.lateral, d.controller.lateral));
  CHECK(same(c.controller.longitudinal, d.controller.longitudinal));
  CHECK(same(c.controller.height, d.controller.height));
  CHECK(same(c.controller.yaw, d.controller.yaw));
  CHECK(c.controller.setpoint_m == d.controller.setpoint_m);
  CHECK(c.controller.latency_ms == d.controller.latency_ms);
  CHECK(c.controller.euler_angle_max_rad ==
        Catch::Detail::Approx(d.controller.euler_angle_max_rad).epsilon(1e-3));
  CHECK(c.filter.position_cutoff_hz == d.filter.position_cutoff_hz);
  CHECK(c.supervisor.lost_hover_ms == 100);
  CHECK(c.supervisor.lost_land_ms == 5000);
  CHECK(c.supervisor.max_pose_age_ms == d.supervisor.max_pose_age_ms);
}

TEST_CASE("config: values land in the right fields, in SI units", "[follower][config]") {
  const FollowerConfig c = parse_follower_yaml(R"(
control:
  variant: improved
  setpoint: {x_m: 2.0, y_m: 0.1}
  roll: {kp_frac_per_m: 0.4, ki_frac_per_m_s: 0.05, kd_frac_s_per_m: 0.3}
  yaw: {kp_frac_per_rad: 2.0}
  drone: {euler_angle_max_deg: 20}
filter: {kind: alpha-beta, position_cutoff_hz: 2.5}
supervisor: {lost_hover_ms: 150, lost_land_ms: 3000}
pipeline: {centre: bbox, solver: lambda-twist, track: false}
)");
  CHECK(c.controller.variant == ControllerVariant::Improved);
  CHECK(c.controller.setpoint_m == Eigen::Vector3d(2.0, 0.1, 0.0));
  CHECK(c.controller.lateral.kp == 0.4);
  CHECK(c.controller.lateral.ki == 0.05);
  CHECK(c.controller.lateral.kd == 0.3);
  CHECK(c.controller.longitudinal.kp == ControllerConfig{}.longitudinal.kp);  // untouched
  CHECK(c.controller.yaw.kp == 2.0);
  CHECK(c.controller.euler_angle_max_rad == Catch::Detail::Approx(20 * M_PI / 180));
  CHECK(c.filter.kind == FilterKind::AlphaBeta);
  CHECK(c.filter.position_cutoff_hz == 2.5);
  CHECK(c.supervisor.lost_hover_ms == 150);
  CHECK(c.supervisor.lost_land_ms == 3000);
  CHECK(c.pipeline.centre == CentreKind::BoundingBox);
  CHECK(c.pipeline.pose.solver == tandem::pose::P3PSolver::LambdaTwist);
  CHECK_FALSE(c.pipeline.track);
  CHECK(parse_follower_yaml("pipeline: {solver: ding}\n").pipeline.pose.solver ==
        tandem::pose::P3PSolver::Ding);
  CHECK(parse_follower_yaml("").controller.lateral.kp == ControllerConfig{}.lateral.kp);
  CHECK(parse_follower_yaml("control:\n  roll:\n").controller.lateral.kp ==
        ControllerConfig{}.lateral.kp);  // empty sections keep the defaults
}

TEST_CASE("config: bad input is a one-line std::invalid_argument naming the key",
          "[follower][config]") {
  const std::pair<const char*, const char*> cases[] = {
      {"control: {roll: {kp_frac_per_m: -1}}",
       "f.yaml: control.roll.kp_frac_per_m = -1 is out of range [0, 5]"},
      {"control: {roll: {kp_frac_per_m: 9}}", "control.roll.kp_frac_per_m = 9 is out of range"},
      {"control: {roll: {kp_per_m: 0.5}}",
       "f.yaml: control.roll.kp_per_m: wrong unit, expected control.roll.kp_frac_per_m"},
      {"filter: {position_cutoff_khz: 4}", "filter.position_cutoff_khz: wrong unit"},
      {"filter: {position_cutoff: 4}", "filter.position_cutoff: wrong unit"},
      {"supervisor: {lost_hover_s: 0.1}", "supervisor.lost_hover_s: wrong unit"},
      {"control: {rol: {kp_frac_per_m: 0.5}}", "f.yaml: control.rol.kp_frac_per_m: unknown key"},
      {"colour: red", "f.yaml: colour: unknown key"},
      {"control: {roll: {kp_frac_per_m: fast}}", "control.roll.kp_frac_per_m: expected a number"},
      {"control: {variant: fancy}", "control.variant: expected paper or improved"},
      {"pipeline: {track: maybe}", "pipeline.track: expected true or false"},
      {"filter: {position_cutoff_hz: 40}", "filter.position_cutoff_hz = 40 is out of range"},
      {"supervisor: {lost_hover_ms: 500, lost_land_ms: 400}", "lost_land_ms must be longer"},
      {"control: {roll: [1, 2]}", "f.yaml: control.roll: expected a mapping"},
      {"supervisor: 5", "f.yaml: supervisor: expected a mapping"},
      {"control: {roll: {kp_frac_per_m: [1]}}", "control.roll.kp_frac_per_m: expected a number"},
      {"- a\n- b", "f.yaml: expected a mapping of sections"},
      {"control: {roll: {kp_frac_per_m: 1}", "f.yaml: malformed YAML at line"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string e = error_of(yaml);
    INFO(yaml << " -> " << e);
    CHECK(e.find(expected) != std::string::npos);
    CHECK(e.find('\n') == std::string::npos);
  }
  // Nothing is applied from a document with an error.
  FollowerConfig c;
  CHECK_THROWS_AS(apply_follower_yaml(
                      "control: {roll: {kp_frac_per_m: 0.2}, pitch: {kp_frac_per_m: -1}}", "x", &c),
                  std::invalid_argument);
  CHECK(c.controller.lateral.kp == ControllerConfig{}.lateral.kp);
}

// Found by the follower_config fuzz target (tests/fuzz): a non-scalar key escaped as
// yaml-cpp's bad-conversion exception, and a self-referencing alias recursed until the
// stack overflowed.
TEST_CASE("config: non-name keys and alias loops or blow-ups are errors, not crashes",
          "[follower][config]") {
  CHECK(error_of("{[1]: 2}") == "f.yaml: top level: a key must be a plain name");
  CHECK(error_of("control: {? {a: 1} : 2}") == "f.yaml: control: a key must be a plain name");
  CHECK(error_of("control: &c {roll: *c}").find("nested deeper than 16") != std::string::npos);
  // 10 aliases of 10 aliases of ... empty maps: 10^6 paths from a few hundred bytes.
  std::string yaml = "a0: &a0 {}\n";
  for (int level = 1; level <= 6; ++level) {
    yaml += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " {";
    for (int i = 0; i < 10; ++i)
      yaml += (i ? ", k" : "k") + std::to_string(i) + ": *a" + std::to_string(level - 1);
    yaml += "}\n";
  }
  CHECK(error_of(yaml) == "f.yaml: more than 10000 keys (aliases?)");
}
