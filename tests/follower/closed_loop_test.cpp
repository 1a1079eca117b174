// The follower's closed loop on the one drone model (closed_loop.hpp): 0.5 m step
// responses settle without oscillation, a moving leader is followed, and marker loss
// makes the model hover, then land. Figures are printed by follower_step_response.
#include <catch2/catch.hpp>

#include "closed_loop.hpp"

using namespace tandem;
using follower_test::LoopOptions;
using follower_test::LoopResult;

namespace {
LoopOptions with_variant(follower::ControllerVariant v) {
  LoopOptions o;
  o.config.controller.variant = v;
  if (v == follower::ControllerVariant::Improved)
    o.config.filter.kind = follower::FilterKind::AlphaBeta;
  return o;
}
}  // namespace

TEST_CASE("closed loop: 0.5 m lateral and longitudinal steps settle without oscillation",
          "[follower][closed-loop]") {
  for (auto variant : {follower::ControllerVariant::Paper, follower::ControllerVariant::Improved}) {
    for (int axis = 0; axis < 2; ++axis) {
      for (double sign : {1.0, -1.0}) {
        LoopOptions o = with_variant(variant);
        (axis == 0 ? o.offset_x_m : o.offset_y_m) = 0.5 * sign;
        const LoopResult r = follower_test::run_closed_loop(o);
        const follower_test::StepFigures s =
            follower_test::step_figures(r, axis, o.config.controller.setpoint_m, 0.05);
        INFO("variant " << int(variant) << " axis " << axis << " sign " << sign << ": overshoot "
                        << s.overshoot_frac << ", settling " << s.settling_s << " s, final "
                        << s.final_abs_m << " m, crossings " << s.zero_crossings);
        REQUIRE(r.followed);
        CHECK(s.initial_m == Catch::Detail::Approx(0.5 * sign).margin(0.01));
        CHECK(s.overshoot_frac < 0.05);  // measured 0-3 %
        CHECK(s.settling_s < 3.5);       // into +-5 cm; measured 2.6-3.0 s
        CHECK(s.settling_s > 1.0);       // the drone cannot jump
        CHECK(s.zero_crossings == 0);    // no oscillation beyond +-2.5 cm
        CHECK(s.final_abs_m < 0.015);    // settled on the setpoint
        // The other horizontal axis stays put.
        const follower_test::StepFigures other =
            follower_test::step_figures(r, 1 - axis, o.config.controller.setpoint_m, 0.05);
        CHECK(other.settling_s < 0);
      }
    }
  }
}

TEST_CASE("closed loop: height step and yaw keep the pattern centred", "[follower][closed-loop]") {
  LoopOptions o;
  o.offset_z_m = -0.5;
  const LoopResult r = follower_test::run_closed_loop(o);
  const follower_test::StepFigures s =
      follower_test::step_figures(r, 2, o.config.controller.setpoint_m, 0.05);
  CHECK(s.overshoot_frac < 0.05);
  CHECK(s.settling_s < 4.0);
  CHECK(s.zero_crossings == 0);
  // A lateral step turns the pattern off the axis; the yaw PD brings the bearing back.
  LoopOptions y;
  y.offset_y_m = 0.5;
  const LoopResult ry = follower_test::run_closed_loop(y);
  double peak = 0;
  for (const auto& x : ry.samples)
    peak = std::max(peak, std::fabs(x.bearing_rad));
  CHECK(peak > 0.1);  // 0.5 m at 1.6 m is 17 degrees at the start
  CHECK(std::fabs(ry.samples.back().bearing_rad) < 0.01);
}

TEST_CASE("closed loop: Improved follows a leader flying a line closer than Paper",
          "[follower][closed-loop]") {
  double rmse[2];
  for (int v = 0; v < 2; ++v) {
    LoopOptions o = with_variant(v == 0 ? follower::ControllerVariant::Paper
                                        : follower::ControllerVariant::Improved);
    o.follow_s = 20;
    o.leader_motion = [](double t) {
      follower_test::LeaderPose p;
      p.y_m = std::sin(2 * M_PI * t / 8.0);  // +-1 m, 0.8 m/s at the centre
      return p;
    };
    const LoopResult r = follower_test::run_closed_loop(o);
    double sum = 0;
    int n = 0;
    for (const auto& x : r.samples) {
      if (x.t_s < 4) continue;
      sum += x.position_m.y() * x.position_m.y();
      ++n;
    }
    rmse[v] = std::sqrt(sum / n);
    CHECK(r.samples.back().state == follower::FollowerState::Follow);
  }
  INFO("lateral RMSE paper " << rmse[0] << " m, improved " << rmse[1] << " m");
  CHECK(rmse[0] < 0.25);  // measured 0.195 m
  CHECK(rmse[1] < 0.9 * rmse[0]);
}

TEST_CASE("closed loop: marker loss hovers the drone, then lands it; reacquiring resumes",
          "[follower][closed-loop]") {
  LoopOptions o;
  o.follow_s = 12;
  o.visible = [](double t) { return t < 2.0; };  // the pattern vanishes at 2 s
  const LoopResult r = follower_test::run_closed_loop(o);
  bool hovered = false, landed = false;
  double hover_at = -1, land_at = -1;
  for (const auto& x : r.samples) {
    if (x.t_s < 2.0) continue;
    if (!hovered && x.command.mode == msg::CommandMode::Hover) {
      hovered = true;
      hover_at = x.t_s;
    }
    if (!landed && x.command.mode == msg::CommandMode::Land) {
      landed = true;
      land_at = x.t_s;
    }
  }
  INFO("hover at " << hover_at << " s, land at " << land_at << " s");
  // The last frame with the pattern is captured just before 2 s; hover reaches the model
  // within lost_hover_ms + processing + transport, land 5 s after that capture.
  CHECK(hovered);
  CHECK(hover_at < 2.0 + 0.10 + 0.02 + 0.03 + 0.011);
  CHECK(landed);
  CHECK(land_at > 6.9);
  CHECK(land_at < 7.1);
  CHECK(r.final_truth.phase == sim::FlightPhase::Landed);

  LoopOptions back;
  back.follow_s = 6;
  back.visible = [](double t) { return t < 1.0 || t > 2.0; };  // 1 s gap
  const LoopResult rb = follower_test::run_closed_loop(back);
  bool lost = false;
  for (const auto& x : rb.samples)
    lost = lost || x.state == follower::FollowerState::Lost;
  CHECK(lost);
  CHECK(rb.samples.back().state == follower::FollowerState::Follow);
  CHECK(rb.samples.back().command.mode == msg::CommandMode::Move);
}
