// Pid, LowPassFilter, PoseFilter and the FollowingController's signs and variants.
#include <catch2/catch.hpp>
#include <cmath>

#include "tandem/follower/controller.hpp"
#include "tandem/follower/low_pass_filter.hpp"
#include "tandem/follower/pid.hpp"
#include "tandem/follower/pose_filter.hpp"

using namespace tandem::follower;
using Approx = Catch::Detail::Approx;

TEST_CASE("Pid: P on the error, D on the measurement's rate, output limit", "[follower][control]") {
  Pid pid({2.0, 0.0, 0.5, 0.0, 1.0});
  CHECK(pid.update(0.1, 0.0, 0.01) == Approx(0.2));
  // Moving towards the setpoint (measurement rising while the error is positive) brakes.
  CHECK(pid.update(0.1, 0.2, 0.01) == Approx(0.2 - 0.1));
  CHECK(pid.terms().d == Approx(-0.1));
  // A setpoint jump changes the error only: no derivative kick.
  CHECK(pid.update(0.3, 0.0, 0.01) == Approx(0.6));
  CHECK(pid.terms().d == 0);
  CHECK(pid.update(5.0, 0.0, 0.01) == 1.0);
  CHECK(pid.terms().saturated);
  CHECK(pid.update(-5.0, 0.0, 0.01) == -1.0);
}

TEST_CASE("Pid: the integral is capped and does not wind up in saturation", "[follower][control]") {
  Pid pid({0.5, 1.0, 0.0, 0.3, 1.0});
  for (int i = 0; i < 100; ++i)
    pid.update(0.2, 0.0, 0.01);  // 1 s of 0.2 m: ki * 0.2 m s = 0.2
  CHECK(pid.terms().i == Approx(0.2).margin(1e-9));
  for (int i = 0; i < 1000; ++i)
    pid.update(0.4, 0.0, 0.01);
  CHECK(pid.terms().i == Approx(0.3));  // capped
  // Saturated by a large error: the integral does not grow beyond what it had.
  Pid sat({1.0, 1.0, 0.0, 0.5, 1.0});
  for (int i = 0; i < 500; ++i)
    sat.update(3.0, 0.0, 0.01);
  CHECK(sat.terms().i == Approx(0.0));
  CHECK(sat.terms().output == 1.0);
  // Unwinding (error of the other sign) is always allowed.
  Pid back({1.0, 1.0, 0.0, 0.5, 1.0});
  for (int i = 0; i < 50; ++i)
    back.update(0.2, 0.0, 0.01);
  const double before = back.terms().i;
  back.update(-3.0, 0.0, 0.01);
  CHECK(back.terms().i < before);
  back.reset();
  CHECK(back.terms().i == 0);
}

TEST_CASE("LowPassFilter: first sample passes, then 1 - exp(-2 pi fc t)", "[follower][control]") {
  LowPassFilter f(1.0);
  CHECK(f.update(2.0, 0.01) == 2.0);
  f.reset_to(0.0);
  const double tau = 1 / (2 * M_PI);
  double y = 0;
  for (int i = 0; i < 100; ++i)
    y = f.update(1.0, tau / 100);
  CHECK(y == Approx(1 - std::exp(-1.0)).epsilon(1e-9));
  LowPassFilter off(0.0);
  off.update(1.0, 0.01);
  CHECK(off.update(5.0, 0.01) == 5.0);  // cut-off 0: no filtering
}

TEST_CASE("PoseFilter: low-pass settles, alpha-beta tracks a ramp without lag",
          "[follower][control]") {
  FilterConfig c;
  c.position_cutoff_hz = 3;
  for (FilterKind kind : {FilterKind::LowPass, FilterKind::AlphaBeta}) {
    c.kind = kind;
    PoseFilter f(c);
    for (int i = 0; i <= 300; ++i) {  // 5 s at 60 Hz, y moving at 0.5 m/s
      const double t = i / 60.0;
      f.update({1.6, 0.5 * t, 0.0}, 0.0, 0.0, uint64_t(std::llround(t * 1e6)));
    }
    const FilteredPose& s = f.state();
    CHECK(s.velocity_m_s.y() == Approx(0.5).margin(0.01));
    CHECK(s.position_m.x() == Approx(1.6).margin(1e-6));
    if (kind == FilterKind::AlphaBeta) {
      CHECK(s.position_m.y() == Approx(2.5).margin(0.005));
    } else {
      CHECK(s.position_m.y() < 2.5 - 0.01);  // a first-order filter lags a ramp
    }
    const FilteredPose p = f.predict(s.capture_us + 100000);
    CHECK(p.position_m.y() - s.position_m.y() == Approx(0.05).margin(0.002));
  }
}

TEST_CASE("PoseFilter: restarts after a gap, filters yaw across +-pi", "[follower][control]") {
  FilterConfig c;
  c.reset_after_ms = 300;
  PoseFilter f(c);
  f.update({1.6, 0, 0}, M_PI - 0.01, 0.0, 1000000);
  f.update({1.6, 0, 0}, -M_PI + 0.01, 0.0, 1016667);
  CHECK(std::fabs(f.state().yaw_rad) > 3.1);            // stays near pi, never passes through 0
  f.update({2.0, 0.3, 0}, 0.0, 0.0, 1016667 + 400000);  // 400 ms later: start again
  CHECK(f.state().position_m.y() == 0.3);
  CHECK(f.state().velocity_m_s.norm() == 0);
}

namespace {
FilteredPose at(const Eigen::Vector3d& p, double yaw = 0, double bearing = 0) {
  FilteredPose f;
  f.valid = true;
  f.capture_us = 1000000;
  f.position_m = p;
  f.yaw_rad = yaw;
  f.bearing_rad = bearing;
  return f;
}
}  // namespace

TEST_CASE("FollowingController: command signs in the drone's conventions", "[follower][control]") {
  FollowingController c{ControllerConfig{}};
  // Follower 0.3 m to the right of its setpoint (pattern y is the leader's right): roll left.
  CHECK(c.update(at({1.6, 0.3, 0.0}), {}, 1000000).roll < 0);
  // 0.3 m too far back: fly forward = nose down = negative pitch.
  CHECK(c.update(at({1.9, 0.0, 0.0}), {}, 1000000).pitch < 0);
  // 0.3 m below the pattern: climb.
  CHECK(c.update(at({1.6, 0.0, -0.3}), {}, 1000000).gaz > 0);
  // Pattern to the right of the camera axis: turn right (clockwise, positive).
  CHECK(c.update(at({1.6, 0.0, 0.0}, 0, 0.1), {}, 1000000).yaw_rate > 0);
  // At the setpoint, pattern centred: nothing.
  const ControlOutput& still = c.update(at({1.6, 0.0, 0.0}), {}, 1000000);
  CHECK(still.roll == 0);
  CHECK(still.pitch == 0);
  CHECK(still.gaz == 0);
  CHECK(still.yaw_rate == 0);
}

TEST_CASE("FollowingController: errors turn into the follower's body with the relative yaw",
          "[follower][control]") {
  FollowingController c{ControllerConfig{}};
  // Follower turned 90 deg right of the leader's heading: its forward is the leader's
  // right. 0.3 m too far back (pattern x) is then an error to its left: roll left.
  const ControlOutput& u = c.update(at({1.9, 0.0, 0.0}, M_PI / 2), {}, 1000000);
  CHECK(u.roll < 0);
  CHECK(u.pitch == Approx(0).margin(1e-12));
}

TEST_CASE("FollowingController: Improved predicts over the latency and feeds forward",
          "[follower][control]") {
  ControllerConfig cfg;
  cfg.variant = ControllerVariant::Improved;
  cfg.latency_ms = 100;
  FilteredPose p = at({1.6, 0.0, 0.0});
  p.velocity_m_s = {0.0, 0.5, 0.0};  // drifting right relative to the leader
  FollowingController c(cfg);
  const ControlOutput& u = c.update(p, {}, p.capture_us + 20000);
  CHECK(u.used_position_m.y() == Approx(0.5 * 0.12));  // 20 ms old + 100 ms ahead
  // Leader flying right at 1 m/s, the follower too (relative velocity 0): hold the tilt
  // that keeps 1 m/s against drag, atan(0.58 / g) of 12 degrees.
  FollowingController ff(cfg);
  OwnMotion own{true, 0.0, 1.0};
  const ControlOutput& v = ff.update(at({1.6, 0.0, 0.0}), own, 1000000);
  CHECK(v.leader_velocity_m_s.y() == Approx(1.0));
  CHECK(v.roll == Approx(std::atan(0.58 / 9.80665) / 0.2094).epsilon(1e-3));
  // The Paper variant does neither.
  FollowingController paper{ControllerConfig{}};
  CHECK(paper.update(p, own, p.capture_us + 20000).used_position_m.y() == 0);
  CHECK(paper.output().terms.roll.ff == 0);
}
