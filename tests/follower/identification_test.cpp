// The gains in follower.yaml follow from the drone model's step response by the
// documented formulas (docs/follower.md, control): if the model changes, this fails and
// says which gain to re-derive.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "model_identification.hpp"
#include "tandem/follower/follower_config.hpp"

using namespace tandem;
using Approx = Catch::Detail::Approx;

TEST_CASE("identification: the drone model's step response", "[follower][identification]") {
  const follower_test::IdentifiedModel id = follower_test::identify_drone_model();
  // tum_ardrone's identified AR.Drone (the model's source): 0.14 s tilt lag, 12 degrees
  // per full command, drag 0.58 /s, 1.25 s climb lag at 0.7 m/s, 0.04 s yaw lag at 100 deg/s.
  CHECK(id.tilt_tau_s == Approx(0.14).epsilon(0.03));
  CHECK(id.accel_per_frac_m_s2 == Approx(9.80665 * std::tan(0.2 * 0.2094) / 0.2).epsilon(0.01));
  CHECK(id.drag_per_s == Approx(0.58).epsilon(0.03));
  CHECK(id.vz_per_frac_m_s == Approx(0.7).epsilon(0.03));
  CHECK(id.vz_tau_s == Approx(1.25).epsilon(0.03));
  CHECK(id.yaw_rate_per_frac_rad_s == Approx(1.7453).epsilon(0.03));
  CHECK(id.yaw_tau_s == Approx(0.04).epsilon(0.1));
}

TEST_CASE("identification: follower.yaml's gains are the derived ones",
          "[follower][identification]") {
  std::ifstream in(TANDEM_FOLLOWER_YAML);
  std::stringstream ss;
  ss << in.rdbuf();
  const follower::ControllerConfig c = follower::parse_follower_yaml(ss.str()).controller;
  const follower_test::DerivedGains g = follower_test::derive_gains(
      follower_test::identify_drone_model(), follower_test::kHorizontalWn, follower_test::kHeightWn,
      follower_test::kYawWn);
  // Rounded to two significant figures in the file.
  for (const follower::PidGains* axis : {&c.lateral, &c.longitudinal}) {
    CHECK(axis->kp == Approx(g.horizontal_kp).epsilon(0.03));
    CHECK(axis->kd == Approx(g.horizontal_kd).epsilon(0.03));
  }
  CHECK(c.height.kp == Approx(g.height_kp).epsilon(0.03));
  CHECK(c.height.kd == Approx(g.height_kd).epsilon(0.03));
  CHECK(c.yaw.kp == Approx(g.yaw_kp).epsilon(0.03));
}
