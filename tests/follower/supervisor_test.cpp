// Every state transition and timer of the Supervisor, in simulated time (us).
#include <catch2/catch.hpp>

#include "tandem/follower/supervisor.hpp"

using namespace tandem;
using namespace tandem::follower;

namespace {
constexpr uint64_t kMs = 1000;

msg::NavState nav(bool flying, msg::CtrlState ctrl, uint16_t extra_flags = 0) {
  msg::NavState n;
  n.flags.set(msg::NavFlags::kFlying, flying);
  n.flags.bits = uint16_t(n.flags.bits | extra_flags);
  n.ctrl_state = ctrl;
  return n;
}

msg::Heartbeat proxy(msg::FailsafeLevel level, msg::FailsafeCause cause) {
  msg::Heartbeat h;
  h.node = msg::NodeId::Proxy;
  h.failsafe = level;
  h.failsafe_cause = cause;
  return h;
}

// Idle -> TakeOff -> Acquire -> Follow at t = 1 s, NavState every 50 ms until `until`.
struct Flight {
  Supervisor s;
  uint64_t t = 0;
  explicit Flight(SupervisorConfig c = {}) : s(c) {
    s.on_operator(OperatorCommand::Start, t);
    REQUIRE(s.state() == FollowerState::TakeOff);
    REQUIRE(s.directive() == Directive::TakeOff);
    advance(500 * kMs, false);
    s.on_navstate(nav(true, msg::CtrlState::Hovering), t);
    REQUIRE(s.state() == FollowerState::Acquire);
    REQUIRE(s.reason() == StateReason::Airborne);
    REQUIRE(s.directive() == Directive::Hover);
    advance(500 * kMs, true);
    s.on_good_pose(t - 10 * kMs, t);
    REQUIRE(s.state() == FollowerState::Follow);
    REQUIRE(s.directive() == Directive::Follow);
  }
  // Time passes with NavState every 50 ms (and good poses at 60 Hz if `poses`).
  void advance(uint64_t dt, bool poses, bool flying = true) {
    const uint64_t end = t + dt;
    uint64_t next_pose = t;
    while (t < end) {
      t += kMs;
      if (t % (50 * kMs) == 0) s.on_navstate(nav(flying, msg::CtrlState::Flying), t);
      if (poses && t >= next_pose) {
        s.on_good_pose(t - 10 * kMs, t);
        next_pose += 16667;
      }
      s.tick(t);
    }
  }
};
}  // namespace

TEST_CASE("supervisor: idle until Start, and quitting on the ground finishes at once",
          "[follower][supervisor]") {
  Supervisor s;
  CHECK(s.state() == FollowerState::Idle);
  CHECK(s.directive() == Directive::None);
  s.on_good_pose(0, 0);  // a pose alone does nothing
  s.on_navstate(nav(false, msg::CtrlState::Landed), 1000);
  CHECK(s.state() == FollowerState::Idle);
  s.on_operator(OperatorCommand::Land, 2000);
  CHECK(s.state() == FollowerState::Idle);
  s.on_operator(OperatorCommand::Quit, 3000);
  CHECK(s.finished());
  s.on_operator(OperatorCommand::Start, 4000);  // no take-off after quit
  CHECK(s.state() == FollowerState::Idle);
}

TEST_CASE("supervisor: the full flight, Start to Landed", "[follower][supervisor]") {
  Flight f;
  f.advance(2000 * kMs, true);
  CHECK(f.s.state() == FollowerState::Follow);
  f.s.on_operator(OperatorCommand::Quit, f.t);
  CHECK(f.s.state() == FollowerState::Land);
  CHECK(f.s.reason() == StateReason::OperatorQuit);
  CHECK(f.s.directive() == Directive::Land);
  CHECK_FALSE(f.s.finished());
  f.advance(1000 * kMs, true);
  CHECK(f.s.state() == FollowerState::Land);  // poses do not resume following while landing
  f.s.on_navstate(nav(false, msg::CtrlState::Landed), f.t);
  CHECK(f.s.state() == FollowerState::Landed);
  CHECK(f.s.reason() == StateReason::Touchdown);
  CHECK(f.s.directive() == Directive::None);
  CHECK(f.s.finished());
}

TEST_CASE("supervisor: marker loss hovers within 100 ms, lands after 5 s",
          "[follower][supervisor]") {
  Flight f;
  const uint64_t last_capture = f.t - 10 * kMs;
  f.advance(89 * kMs, false);  // 99 ms after the last good capture
  CHECK(f.s.state() == FollowerState::Follow);
  f.advance(2 * kMs, false);  // 101 ms
  CHECK(f.s.state() == FollowerState::Lost);
  CHECK(f.s.reason() == StateReason::PoseLost);
  CHECK(f.s.directive() == Directive::Hover);
  while (f.t - last_capture <= 5000 * kMs - kMs)
    f.advance(kMs, false);
  CHECK(f.s.state() == FollowerState::Lost);
  f.advance(2 * kMs, false);
  CHECK(f.s.state() == FollowerState::Land);
  CHECK(f.s.reason() == StateReason::PoseLostTooLong);
}

TEST_CASE("supervisor: reacquiring the pattern resumes following", "[follower][supervisor]") {
  Flight f;
  f.advance(2000 * kMs, false);
  REQUIRE(f.s.state() == FollowerState::Lost);
  f.s.on_good_pose(f.t - 5 * kMs, f.t);
  CHECK(f.s.state() == FollowerState::Follow);
  CHECK(f.s.reason() == StateReason::PoseAcquired);
  // The land timer restarts from the new pose: another 4 s of loss is only a hover.
  f.advance(4000 * kMs, false);
  CHECK(f.s.state() == FollowerState::Lost);
}

TEST_CASE("supervisor: timers are configurable", "[follower][supervisor]") {
  SupervisorConfig c;
  c.lost_hover_ms = 300;
  c.lost_land_ms = 1000;
  Flight f(c);
  f.advance(250 * kMs, false);
  CHECK(f.s.state() == FollowerState::Follow);
  f.advance(100 * kMs, false);
  CHECK(f.s.state() == FollowerState::Lost);
  f.advance(700 * kMs, false);
  CHECK(f.s.state() == FollowerState::Land);
}

TEST_CASE("supervisor: a pose older than max_pose_age_ms is not fresh and does not count",
          "[follower][supervisor]") {
  SupervisorConfig c;
  c.max_pose_age_ms = 60;
  Supervisor s(c);
  CHECK(s.pose_fresh(1000 * kMs, 1060 * kMs));
  CHECK_FALSE(s.pose_fresh(1000 * kMs, 1061 * kMs));
  CHECK_FALSE(s.pose_fresh(1001 * kMs, 1000 * kMs));  // from the future: a clock error
  s.on_operator(OperatorCommand::Start, 0);
  s.on_navstate(nav(true, msg::CtrlState::Hovering), 100 * kMs);
  REQUIRE(s.state() == FollowerState::Acquire);
  s.on_good_pose(100 * kMs, 200 * kMs);  // 100 ms old on arrival
  CHECK(s.state() == FollowerState::Acquire);
  s.on_good_pose(190 * kMs, 200 * kMs);
  CHECK(s.state() == FollowerState::Follow);
}

TEST_CASE("supervisor: take-off and acquire time-outs land", "[follower][supervisor]") {
  Supervisor s;
  s.on_operator(OperatorCommand::Start, 0);
  for (uint64_t t = 0; t <= 10000 * kMs; t += 50 * kMs)
    s.on_navstate(nav(false, msg::CtrlState::TakingOff), t);
  s.tick(10000 * kMs);
  CHECK(s.state() == FollowerState::TakeOff);
  s.tick(10001 * kMs);
  CHECK(s.state() == FollowerState::Land);
  CHECK(s.reason() == StateReason::TakeOffTimeout);

  Supervisor a;
  a.on_operator(OperatorCommand::Start, 0);
  a.on_navstate(nav(true, msg::CtrlState::Hovering), 0);
  for (uint64_t t = 0; t <= 15001 * kMs; t += 50 * kMs)
    a.on_navstate(nav(true, msg::CtrlState::Hovering), t);
  a.tick(15001 * kMs + 1);
  CHECK(a.state() == FollowerState::Land);
  CHECK(a.reason() == StateReason::AcquireTimeout);
}

TEST_CASE("supervisor: operator Land in flight, Start again after landing",
          "[follower][supervisor]") {
  Flight f;
  f.s.on_operator(OperatorCommand::Land, f.t);
  CHECK(f.s.state() == FollowerState::Land);
  CHECK(f.s.reason() == StateReason::OperatorLand);
  f.s.on_navstate(nav(false, msg::CtrlState::Landed), f.t + kMs);
  CHECK(f.s.state() == FollowerState::Landed);
  CHECK_FALSE(f.s.finished());
  f.s.on_operator(OperatorCommand::Start, f.t + 2 * kMs);
  CHECK(f.s.state() == FollowerState::TakeOff);
}

TEST_CASE("supervisor: the proxy's failsafe: Hover holds, Land lands", "[follower][supervisor]") {
  Flight f;
  f.s.on_heartbeat(proxy(msg::FailsafeLevel::Hover, msg::FailsafeCause::NavdataStale), f.t);
  CHECK(f.s.state() == FollowerState::Follow);
  CHECK(f.s.directive() == Directive::Hover);
  f.s.on_heartbeat(proxy(msg::FailsafeLevel::None, msg::FailsafeCause::None), f.t);
  CHECK(f.s.directive() == Directive::Follow);
  msg::Heartbeat leader = proxy(msg::FailsafeLevel::Land, msg::FailsafeCause::SerialSilence);
  leader.node = msg::NodeId::Leader;  // someone else's failsafe is not ours
  f.s.on_heartbeat(leader, f.t);
  CHECK(f.s.state() == FollowerState::Follow);
  f.s.on_heartbeat(proxy(msg::FailsafeLevel::Land, msg::FailsafeCause::NavdataStale), f.t);
  CHECK(f.s.state() == FollowerState::Land);
  CHECK(f.s.reason() == StateReason::ProxyFailsafe);
}

TEST_CASE("supervisor: NavState silence, emergency, low battery, landing by itself",
          "[follower][supervisor]") {
  {
    Flight f;
    const uint64_t t0 = f.t;
    while (f.t < t0 + 550 * kMs) {
      f.t += kMs;
      f.s.on_good_pose(f.t - 10 * kMs, f.t);  // poses go on, NavState stops
    }
    // After navstate_timeout_ms: hold (Hover), the state kept for a resume.
    CHECK(f.s.state() == FollowerState::Follow);
    CHECK(f.s.navstate_lost());
    CHECK(f.s.directive() == Directive::Hover);
    while (f.t < t0 + 2490 * kMs) {
      f.t += kMs;
      f.s.on_good_pose(f.t - 10 * kMs, f.t);
    }
    CHECK(f.s.directive() == Directive::Hover);
    while (f.t < t0 + 2510 * kMs) {
      f.t += kMs;
      f.s.on_good_pose(f.t - 10 * kMs, f.t);
    }
    // navstate_land_ms: land.
    CHECK(f.s.state() == FollowerState::Land);
    CHECK(f.s.reason() == StateReason::NavStateStale);
    CHECK_FALSE(f.s.navstate_lost());
    CHECK(f.s.directive() == Directive::Land);
  }
  {
    Flight f;
    f.s.on_navstate(nav(false, msg::CtrlState::Default, msg::NavFlags::kEmergency), f.t);
    CHECK(f.s.state() == FollowerState::Landed);
    CHECK(f.s.reason() == StateReason::DroneEmergency);
  }
  {
    Flight f;
    f.s.on_navstate(nav(true, msg::CtrlState::Flying, msg::NavFlags::kLowBattery), f.t);
    CHECK(f.s.state() == FollowerState::Land);
    CHECK(f.s.reason() == StateReason::DroneLowBattery);
  }
  {
    Flight f;  // the drone landed on its own (e.g. the proxy's failsafe)
    f.s.on_navstate(nav(false, msg::CtrlState::Landed), f.t);
    CHECK(f.s.state() == FollowerState::Landed);
    CHECK(f.s.reason() == StateReason::Touchdown);
  }
}

TEST_CASE("supervisor: NavState back within navstate_land_ms resumes, or finds the drone landed",
          "[follower][supervisor]") {
  {
    Flight f;  // a restarted drone-proxy: NavState back after 1.5 s, the drone still flying
    f.advance(1500 * kMs, true, true);
    const uint64_t t0 = f.t;
    while (f.t < t0 + 1500 * kMs) {
      f.t += kMs;
      f.s.on_good_pose(f.t - 10 * kMs, f.t);
    }
    CHECK(f.s.navstate_lost());
    CHECK(f.s.directive() == Directive::Hover);
    f.s.on_navstate(nav(true, msg::CtrlState::Hovering), f.t);
    CHECK_FALSE(f.s.navstate_lost());
    CHECK(f.s.state() == FollowerState::Follow);
    CHECK(f.s.directive() == Directive::Follow);
  }
  {
    Flight f;  // back after the AR.Drone's com watchdog landed it: Landed, no take-off
    const uint64_t t0 = f.t;
    while (f.t < t0 + 2200 * kMs) {
      f.t += kMs;
      f.s.tick(f.t);
    }
    CHECK(f.s.navstate_lost());
    f.s.on_navstate(nav(false, msg::CtrlState::Landed), f.t);
    CHECK(f.s.state() == FollowerState::Landed);
    CHECK(f.s.reason() == StateReason::Touchdown);
    CHECK(f.s.directive() == Directive::None);
  }
  {
    Flight f;  // lost while landing: Land goes on (no Hover over a Land)
    f.s.on_operator(OperatorCommand::Land, f.t);
    const uint64_t t0 = f.t;
    while (f.t < t0 + 1000 * kMs) {
      f.t += kMs;
      f.s.tick(f.t);
    }
    CHECK(f.s.directive() == Directive::Land);
  }
}

TEST_CASE("supervisor: acquires only once the drone's own take-off is over",
          "[follower][supervisor]") {
  // The AR.Drone raises Flying with the motors; until ctrl_state leaves TakingOff its
  // automatic climb ignores PCMD, so the pattern seen meanwhile is not followed yet.
  Supervisor s;
  s.on_operator(OperatorCommand::Start, 0);
  for (uint64_t t = 50 * kMs; t <= 2000 * kMs; t += 50 * kMs) {
    s.on_navstate(nav(true, msg::CtrlState::TakingOff), t);
    s.on_good_pose(t - 10 * kMs, t);
    REQUIRE(s.state() == FollowerState::TakeOff);
    REQUIRE(s.directive() == Directive::TakeOff);
  }
  s.on_navstate(nav(false, msg::CtrlState::Hovering), 2050 * kMs);  // no Flying flag yet
  CHECK(s.state() == FollowerState::TakeOff);
  s.on_navstate(nav(true, msg::CtrlState::Hovering), 2100 * kMs);
  CHECK(s.state() == FollowerState::Acquire);
  CHECK(s.reason() == StateReason::Airborne);
  s.on_good_pose(2110 * kMs, 2117 * kMs);
  CHECK(s.state() == FollowerState::Follow);
  // Flying (PCMD control) counts as over too.
  Supervisor f;
  f.on_operator(OperatorCommand::Start, 0);
  f.on_navstate(nav(true, msg::CtrlState::Flying), 100 * kMs);
  CHECK(f.state() == FollowerState::Acquire);
}

TEST_CASE("supervisor: finish_after_landing: any landing finishes, not the idle ground",
          "[follower][supervisor]") {
  {
    Supervisor s;
    s.finish_after_landing();
    CHECK_FALSE(s.finished());  // Idle: the flight is still to come
    s.on_operator(OperatorCommand::Start, 0);
    CHECK(s.state() == FollowerState::TakeOff);
  }
  {
    Flight f;  // a failsafe landing, no Quit
    f.s.finish_after_landing();
    f.advance(5200 * kMs, false);
    REQUIRE(f.s.state() == FollowerState::Land);
    CHECK(f.s.reason() == StateReason::PoseLostTooLong);
    CHECK_FALSE(f.s.finished());
    f.s.on_navstate(nav(false, msg::CtrlState::Landed), f.t);
    CHECK(f.s.state() == FollowerState::Landed);
    CHECK(f.s.finished());
  }
  {
    Flight f;  // already down when it is asked
    f.s.on_operator(OperatorCommand::Land, f.t);
    f.s.on_navstate(nav(false, msg::CtrlState::Landed), f.t + kMs);
    REQUIRE(f.s.state() == FollowerState::Landed);
    CHECK_FALSE(f.s.finished());  // without it: waits for Start or Quit
    f.s.finish_after_landing();
    CHECK(f.s.finished());
  }
}
