// Mission state machine: the normal sequence, every failsafe, the reset-in-flight rule
// (never take off again), start preconditions, abort, auto-start.
#include <catch2/catch.hpp>

#include "tandem/leader/mission.hpp"
#include "test_params.hpp"

using namespace tandem;
using namespace tandem::leader;
using msg::CommandMode;
using msg::CtrlState;
using msg::FailsafeCause;
using test::params;
using S = msg::MissionState;

namespace {

msg::NavState nav(CtrlState c, bool flying, uint8_t battery = 80, uint16_t extra_flags = 0) {
  msg::NavState n;
  n.ctrl_state = c;
  n.flags.bits = static_cast<uint16_t>((flying ? msg::NavFlags::kFlying : 0) | extra_flags);
  n.battery_pct = Percent8::from_raw(battery);
  return n;
}
const msg::NavState kLanded = nav(CtrlState::Landed, false);
const msg::NavState kHovering = nav(CtrlState::Hovering, true);
const msg::NavState kTakingOff = nav(CtrlState::TakingOff, true);

// Drives a Mission with NavStates every `period` ms (and ticks every 10 ms).
struct Bench {
  Params p = params({{ParamId::SettleTimeMs, 1000},
                     {ParamId::FlatTrimTimeMs, 200},
                     {ParamId::FailsafeHoverMs, 500}});
  Mission m;
  uint32_t now = 0;
  std::vector<CommandMode> commands;  // what each step asked for

  void boot(ResetCause c = ResetCause::PowerOn) { m.boot(c, now); }
  void run(uint32_t ms, const msg::NavState& n, bool figure_done = false, uint32_t period = 60,
           bool send_nav = true) {
    const uint32_t end = now + ms;
    while (now < end) {
      now += 10;
      if (send_nav && now % period == 0) m.on_navstate(n, now, figure_done, p);
      m.on_tick(now, p);
      if (m.has_command()) commands.push_back(m.command_mode());
    }
  }
  bool ever(CommandMode c) const {
    for (CommandMode x : commands)
      if (x == c) return true;
    return false;
  }
};

}  // namespace

TEST_CASE("mission: wait for link, trim, take off, settle, fly, settle, land, done", "[mission]") {
  Bench b;
  b.boot();
  CHECK(b.m.state() == S::WaitLink);
  CHECK_FALSE(b.m.has_command());
  b.run(200, kLanded);
  CHECK(b.m.state() == S::Ready);
  CHECK(b.m.command_mode() == CommandMode::Land);  // on the ground: stay there
  CHECK(b.m.start(b.now, b.p) == msg::AckStatus::Ok);
  CHECK(b.m.state() == S::FlatTrim);
  CHECK(b.m.command_mode() == CommandMode::FlatTrim);
  // Every state change is queued for the log, in order.
  const S expected[] = {S::WaitLink, S::Ready, S::FlatTrim};
  Transition t;
  for (S s : expected) {
    REQUIRE(b.m.pop_transition(&t));
    CHECK(t.to == s);
  }
  CHECK_FALSE(b.m.pop_transition(&t));
  b.run(300, kLanded);
  CHECK(b.m.state() == S::TakeOff);
  CHECK(b.m.command_mode() == CommandMode::TakeOff);
  b.run(1000, kTakingOff);
  CHECK(b.m.state() == S::TakeOff);
  b.run(100, kHovering);
  CHECK(b.m.state() == S::Settle);
  CHECK(b.m.command_mode() == CommandMode::Move);
  b.run(1100, kHovering);
  CHECK(b.m.state() == S::Fly);
  b.run(3000, nav(CtrlState::Flying, true));
  CHECK(b.m.state() == S::Fly);
  b.run(100, nav(CtrlState::Flying, true), true);
  CHECK(b.m.state() == S::SettleEnd);
  b.run(1100, kHovering, true);
  CHECK(b.m.state() == S::Land);
  CHECK(b.m.command_mode() == CommandMode::Land);
  b.run(500, nav(CtrlState::Landing, true));
  CHECK(b.m.state() == S::Land);
  b.run(100, kLanded);
  CHECK(b.m.state() == S::Done);
  CHECK(b.m.failsafe_level() == msg::FailsafeLevel::None);
}

TEST_CASE("mission: stale NavState -> hover after 200 ms, resume, or land after 1 s",
          "[mission][failsafe]") {
  Bench b;
  b.boot();
  b.run(200, kLanded);
  b.m.start(b.now, b.p);
  b.run(300, kLanded);
  b.run(200, kHovering);
  b.run(1100, kHovering);
  REQUIRE(b.m.state() == S::Fly);
  // Silence: the hover must come after 200 ms, not before.
  const uint32_t last_nav = b.now - b.now % 60;
  b.run(150, kHovering, false, 60, false);
  CHECK(b.m.state() == S::Fly);
  b.run(80, kHovering, false, 60, false);
  CHECK(b.m.state() == S::FailsafeHover);
  CHECK(b.m.failsafe_cause() == FailsafeCause::NavdataStale);
  CHECK(b.m.command_mode() == CommandMode::Hover);
  CHECK(b.m.state_since_ms() - last_nav > 200);
  CHECK(b.m.state_since_ms() - last_nav <= 210);
  // Back within 1 s: the figure resumes.
  b.run(60, nav(CtrlState::Hovering, true));
  CHECK(b.m.state() == S::Fly);
  // Silence again, for good: hover, then land after 1 s of silence.
  b.run(400, kHovering, false, 60, false);
  CHECK(b.m.state() == S::FailsafeHover);
  b.run(700, kHovering, false, 60, false);
  CHECK(b.m.state() == S::FailsafeLand);
  CHECK(b.m.failsafe_level() == msg::FailsafeLevel::Land);
  CHECK(b.m.command_mode() == CommandMode::Land);
  b.run(2000, kHovering, false, 60, false);
  CHECK(b.m.state() == S::FailsafeLand);  // keeps landing without link
  b.run(100, kLanded);
  CHECK(b.m.state() == S::Done);
}

TEST_CASE("mission: emergency, low battery and com loss land at once", "[mission][failsafe]") {
  struct Case {
    msg::NavState n;
    FailsafeCause cause;
  };
  const Case cases[] = {
      {nav(CtrlState::Default, false, 80, msg::NavFlags::kEmergency),
       FailsafeCause::DroneEmergency},
      {nav(CtrlState::Flying, true, 80, msg::NavFlags::kLowBattery), FailsafeCause::LowBattery},
      {nav(CtrlState::Flying, true, 15), FailsafeCause::LowBattery},  // below battery_min_pct
      {nav(CtrlState::Flying, true, 80, msg::NavFlags::kComLost), FailsafeCause::ComLost},
  };
  for (const Case& c : cases) {
    CAPTURE(static_cast<int>(c.cause));
    Bench b;
    b.boot();
    b.run(200, kLanded);
    b.m.start(b.now, b.p);
    b.run(300, kLanded);
    b.run(200, kHovering);
    REQUIRE(b.m.state() == S::Settle);
    b.run(60, c.n);
    CHECK(b.m.state() == S::FailsafeLand);
    CHECK(b.m.failsafe_cause() == c.cause);
  }
}

TEST_CASE("mission: a reset while airborne never takes off again: hover, then land",
          "[mission][failsafe]") {
  for (ResetCause cause : {ResetCause::Watchdog, ResetCause::BrownOut, ResetCause::PowerOn}) {
    CAPTURE(static_cast<int>(cause));
    Bench b;
    b.boot(cause);
    b.run(60, nav(CtrlState::Flying, true));
    CHECK(b.m.state() == S::FailsafeHover);
    CHECK(b.m.failsafe_cause() == FailsafeCause::ResetInFlight);
    CHECK(b.m.command_mode() == CommandMode::Hover);
    CHECK(b.m.start(b.now, b.p) == msg::AckStatus::Rejected);  // airborne
    b.run(600, kHovering);
    CHECK(b.m.state() == S::FailsafeLand);
    b.run(1000, nav(CtrlState::Landing, true));
    b.run(100, kLanded);
    CHECK(b.m.state() == S::Done);
    CHECK_FALSE(b.ever(CommandMode::TakeOff));
    CHECK_FALSE(b.ever(CommandMode::FlatTrim));
  }
}

TEST_CASE("mission: start preconditions, abort, auto-start", "[mission]") {
  Bench b;
  b.boot();
  CHECK(b.m.start(b.now, b.p) == msg::AckStatus::Rejected);  // no link yet
  b.run(200, nav(CtrlState::Landed, false, 10));
  CHECK(b.m.start(b.now, b.p) == msg::AckStatus::Rejected);  // battery low
  b.run(200, kLanded);
  REQUIRE(b.m.start(b.now, b.p) == msg::AckStatus::Ok);
  CHECK(b.m.start(b.now, b.p) == msg::AckStatus::Rejected);  // already running
  b.run(300, kLanded);
  b.run(200, kHovering);
  REQUIRE(b.m.state() == S::Settle);
  CHECK(b.m.abort(b.now) == msg::AckStatus::Ok);
  CHECK(b.m.state() == S::FailsafeHover);
  CHECK(b.m.failsafe_cause() == FailsafeCause::Commanded);
  b.run(600, kHovering);
  CHECK(b.m.state() == S::FailsafeLand);
  b.run(100, kLanded);
  CHECK(b.m.state() == S::Done);
  // Take-off that never completes lands after the timeout.
  REQUIRE(b.m.start(b.now, b.p) == msg::AckStatus::Ok);
  b.run(300, kLanded);
  REQUIRE(b.m.state() == S::TakeOff);
  b.run(10100, kTakingOff);
  CHECK(b.m.state() == S::Land);

  // Auto-start only after a power-on or external reset.
  for (ResetCause cause :
       {ResetCause::PowerOn, ResetCause::External, ResetCause::Watchdog, ResetCause::BrownOut}) {
    CAPTURE(static_cast<int>(cause));
    Bench a;
    a.p.set(static_cast<uint8_t>(ParamId::AutoStartDelayS), 2);
    a.boot(cause);
    a.run(1500, kLanded);
    CHECK_FALSE(a.m.auto_start_due(a.now, a.p));
    a.run(1000, kLanded);
    const bool armed = cause == ResetCause::PowerOn || cause == ResetCause::External;
    CHECK(a.m.auto_start_due(a.now, a.p) == armed);
  }
}

TEST_CASE("mission: link lost on the ground waits for it again", "[mission]") {
  Bench b;
  b.boot();
  b.run(200, kLanded);
  REQUIRE(b.m.state() == S::Ready);
  b.run(1100, kLanded, false, 60, false);
  CHECK(b.m.state() == S::WaitLink);
  CHECK_FALSE(b.m.has_command());
  b.run(100, kLanded);
  CHECK(b.m.state() == S::Ready);
}
