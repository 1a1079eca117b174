// Safety rules of the proxy (docs/reliability.md), in simulated time against the
// emulator core and on crafted drone states:
// - no take-off without a fresh TakeOff Command after any landing the proxy did not
//   command (drone restart, com-lost landing, emergency, battery) or a navdata outage;
// - navdata loss is signalled (Heartbeat NavdataStale): hover, REF withheld, then land.
#include <catch2/catch.hpp>

#include "closed_loop.hpp"
#include "tandem/ardrone/navdata_types.hpp"

using namespace tandem;
using msg::CommandMode;
using msg::FailsafeCause;
using msg::FailsafeLevel;
using test::ClosedLoop;
using test::command;
using test::flying_loop;
namespace st = ardrone::state;

namespace {
constexpr uint32_t kRefLand = 290717696, kRefTakeOff = 290718208;

// Runs `seconds` sending `c`, and returns whether the drone left the ground at any time.
bool ever_airborne(ClosedLoop& loop, double seconds, const msg::Command& c) {
  bool up = false;
  for (int i = 0; i < static_cast<int>(seconds * 100); ++i) {
    loop.run(0.01, &c);
    const auto phase = loop.drone().model().truth().phase;
    up = up || phase == sim::FlightPhase::SpinningUp || phase == sim::FlightPhase::TakingOff ||
         phase == sim::FlightPhase::Flying;
  }
  return up;
}

void check_refuses_then_flies(ClosedLoop& loop, FailsafeCause why) {
  // Hover and Move Commands do not fly it again; the Heartbeat says why.
  CHECK_FALSE(ever_airborne(loop, 6.0, command(CommandMode::Move, 0, -0.5, 0.5, 0)));
  CHECK_FALSE(loop.proxy().control().takeoff_bit());
  REQUIRE(!loop.heartbeats.empty());
  CHECK(loop.heartbeats.back().hb.failsafe == FailsafeLevel::Land);
  CHECK(loop.heartbeats.back().hb.failsafe_cause == why);
  // A fresh TakeOff does.
  const auto up = command(CommandMode::TakeOff);
  loop.run(4.0, &up);
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Flying);
  CHECK(loop.heartbeats.back().hb.failsafe == FailsafeLevel::None);
}

// After the drone landed by itself: Hover and Move Commands never fly it again.
bool ever_airborne_after_landing(ClosedLoop& loop) {
  const auto hover = command(CommandMode::Hover);
  for (int i = 0; i < 800 && loop.drone().model().truth().phase != sim::FlightPhase::Landed; ++i)
    loop.run(0.01, &hover);
  REQUIRE(loop.drone().model().truth().phase == sim::FlightPhase::Landed);
  return ever_airborne(loop, 4.0, command(CommandMode::Move, 0, -0.5, 0.5, 0));
}

// The REF words the drone was sent from `from_us` on, with their times.
std::vector<std::pair<uint64_t, uint32_t>> refs(const ClosedLoop& loop, uint64_t from_us) {
  std::vector<std::pair<uint64_t, uint32_t>> out;
  for (const auto& a : loop.at)
    if (a.t_us >= from_us)
      for (const auto& c : ardrone::parse_at_datagram(a.text, nullptr))
        if (c.name == "REF") out.emplace_back(a.t_us, static_cast<uint32_t>(c.int_arg(0)));
  return out;
}
}  // namespace

TEST_CASE("safety: a com-lost landing by the drone is not followed by a take-off",
          "[proxy][safety]") {
  ClosedLoop loop = flying_loop();
  const auto hover = command(CommandMode::Hover);
  loop.set_at_reachable(false);  // the drone hears nothing for 2 s and lands by itself
  loop.run(3.0, &hover);
  CHECK(loop.drone().stats().com_lost_events == 1);
  loop.set_at_reachable(true);
  check_refuses_then_flies(loop, FailsafeCause::ComLost);
}

TEST_CASE("safety: a drone restart in flight is not followed by a take-off", "[proxy][safety]") {
  // Gone for less than navdata_land_ms: the restart shows as bootstrap navdata; for
  // longer: the outage itself lands.
  for (const auto& [gap_s, why] :
       {std::pair<double, FailsafeCause>{0.4, FailsafeCause::ResetInFlight},
        {1.5, FailsafeCause::NavdataStale}}) {
    CAPTURE(gap_s);
    ClosedLoop loop = flying_loop();
    const auto hover = command(CommandMode::Hover);
    loop.set_drone_reachable(false);
    loop.restart_drone();
    loop.run(gap_s, &hover);
    loop.set_drone_reachable(true);
    check_refuses_then_flies(loop, why);
  }
}

TEST_CASE("navdata stale: Heartbeat NavdataStale, hover at 300 ms, REF land at 1 s",
          "[proxy][safety]") {
  ClosedLoop loop = flying_loop();
  const auto fwd = command(CommandMode::Move, 0, -0.5, 0, 0);
  loop.run(0.5, &fwd);
  const uint64_t frozen_us = loop.now_us();
  const size_t hb0 = loop.heartbeats.size();
  loop.set_drone_reachable(false);  // the drone frozen: no navdata, our AT lost
  loop.run(3.0, &fwd);
  std::vector<test::TimedHeartbeat> changes;
  for (size_t i = hb0; i < loop.heartbeats.size(); ++i)
    if (changes.empty() || loop.heartbeats[i].hb.failsafe != changes.back().hb.failsafe)
      changes.push_back(loop.heartbeats[i]);
  REQUIRE(changes.size() == 2);
  // The last packet came up to one demo period (67 ms) before the freeze.
  CHECK(changes[0].hb.failsafe == FailsafeLevel::Hover);
  CHECK(changes[0].hb.failsafe_cause == FailsafeCause::NavdataStale);
  CHECK(changes[0].t_us - frozen_us == Approx(300000 - 33000).margin(35000));
  CHECK(changes[1].hb.failsafe == FailsafeLevel::Land);
  CHECK(changes[1].hb.failsafe_cause == FailsafeCause::NavdataStale);
  CHECK(changes[1].t_us - changes[0].t_us == Approx(700000).margin(2000));
  // What went to the drone: PCMD flag 0 from the hover, no REF until the land, then land.
  for (const auto& a : loop.at) {
    if (a.t_us <= changes[0].t_us) continue;
    for (const auto& c : ardrone::parse_at_datagram(a.text, nullptr)) {
      if (c.name == "PCMD") CHECK(c.int_arg(0) == 0);
      if (c.name == "REF") {
        CHECK(a.t_us >= changes[1].t_us);
        CHECK(static_cast<uint32_t>(c.int_arg(0)) == kRefLand);
      }
    }
  }
  CHECK_FALSE(refs(loop, changes[1].t_us).empty());
  // No NavState reaches the controller meanwhile: the leader firmware's own NavState-stale
  // failsafe (hover at 200 ms, land at 1 s; tests/firmware, "navdata loss") takes over.
  for (const auto& n : loop.navs)
    CHECK(n.t_us <= frozen_us);
  // Back: the outage landed it, and it stays down until a fresh TakeOff.
  loop.set_drone_reachable(true);
  check_refuses_then_flies(loop, FailsafeCause::NavdataStale);
}

TEST_CASE("navdata stale briefly: hover, then Commands are relayed again", "[proxy][safety]") {
  ClosedLoop loop = flying_loop();
  const auto fwd = command(CommandMode::Move, 0, -0.5, 0, 0);
  loop.set_drone_reachable(false);
  loop.run(0.6, &fwd);
  CHECK(loop.proxy().control().failsafe() == FailsafeLevel::Hover);
  CHECK(loop.proxy().control().failsafe_cause() == FailsafeCause::NavdataStale);
  CHECK(loop.proxy().control().takeoff_bit());
  loop.set_drone_reachable(true);
  const uint64_t back_us = loop.now_us();
  loop.run(1.5, &fwd);
  CHECK(loop.proxy().control().failsafe() == FailsafeLevel::None);
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Flying);
  const auto r = refs(loop, back_us + 500000);
  REQUIRE_FALSE(r.empty());
  CHECK(r.back().second == kRefTakeOff);
  CHECK(loop.drone().model().truth().vx_m_s > 0.3);
}

TEST_CASE("a TakeOff while navdata is stale is refused", "[proxy][safety]") {
  ClosedLoop loop;
  loop.set_drone_reachable(false);
  const auto up = command(CommandMode::TakeOff);
  loop.run(1.0, &up);
  CHECK_FALSE(loop.proxy().control().takeoff_bit());
  CHECK(loop.proxy().control().refused() > 0);
  CHECK(loop.proxy().control().failsafe_cause() == FailsafeCause::NavdataStale);
}

TEST_CASE("drone-side landings clear the take-off bit: emergency, battery, unexplained",
          "[proxy][safety]") {
  struct Case {
    uint32_t state;
    FailsafeCause why;
  };
  const Case cases[] = {
      {st::kFlying | st::kEmergency, FailsafeCause::DroneEmergency},
      {st::kEmergency, FailsafeCause::DroneEmergency},
      {st::kLowBattery, FailsafeCause::LowBattery},
      {st::kFlying | st::kComLost, FailsafeCause::ComLost},
      {0, FailsafeCause::ResetInFlight},
      {st::kNavdataBootstrap, FailsafeCause::ResetInFlight},
  };
  for (const Case& c : cases) {
    CAPTURE(c.state);
    proxy::CommandControl cc({}, 0);
    cc.on_navdata(1000, 0);
    REQUIRE(cc.on_command(2000, command(CommandMode::TakeOff), 0, true));
    CHECK(cc.current(0).ref == kRefTakeOff);
    cc.on_navdata(3000, 0);  // still on the ground: take-off in progress, no landing
    CHECK(cc.takeoff_bit());
    cc.on_navdata(50000, st::kFlying);
    cc.on_navdata(100000, c.state);
    cc.tick(100000);
    CHECK_FALSE(cc.takeoff_bit());
    CHECK(cc.current(c.state).ref == kRefLand);
    CHECK(cc.failsafe() == FailsafeLevel::Land);
    CHECK(cc.failsafe_cause() == c.why);
    // Hover keeps the refusal; Land acknowledges it; TakeOff flies again.
    cc.on_command(110000, command(CommandMode::Hover), c.state, true);
    CHECK(cc.failsafe_cause() == c.why);
    CHECK(cc.current(c.state).ref == kRefLand);
    cc.on_command(120000, command(CommandMode::Land), c.state, true);
    CHECK(cc.failsafe() == FailsafeLevel::None);
    cc.on_command(130000, command(CommandMode::TakeOff), 0, true);
    CHECK(cc.takeoff_bit());
  }
}

TEST_CASE("a proxy restarted under a flying drone keeps it flying, and resumes Commands",
          "[proxy][safety]") {
  ClosedLoop loop = flying_loop();
  REQUIRE(loop.drone().model().truth().phase == sim::FlightPhase::Flying);
  // The proxy crashes: no AT, no navdata for 1 s (within the drone's 2 s com watchdog).
  loop.set_drone_reachable(false);
  loop.run(1.0);
  loop.restart_proxy();
  loop.set_drone_reachable(true);
  const uint64_t t0 = loop.now_us();
  // Before the first navdata no REF at all (REF land would land the flying drone).
  const auto hover = command(CommandMode::Hover);
  loop.run(3.0, &hover);
  const auto r = refs(loop, t0);
  REQUIRE(!r.empty());
  for (const auto& [t, ref] : r)
    CHECK(ref == kRefTakeOff);
  CHECK(loop.proxy().control().takeoff_bit());
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Flying);
  CHECK(loop.heartbeats.back().hb.failsafe == FailsafeLevel::None);
  // Move Commands fly it again; Land lands it.
  const auto move = command(CommandMode::Move, 0, -0.3, 0, 0);  // nose down: forward
  loop.run(0.5, &move);
  CHECK(loop.drone().model().truth().vx_m_s > 0.05);
  const auto land = command(CommandMode::Land);
  loop.run(5.0, &land);
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Landed);
}

TEST_CASE("a proxy restarted after the drone's com watchdog landed it does not take off",
          "[proxy][safety]") {
  ClosedLoop loop = flying_loop();
  loop.set_drone_reachable(false);
  loop.run(2.5);  // > 2 s without AT: the drone lands by itself
  loop.restart_proxy();
  loop.set_drone_reachable(true);
  CHECK_FALSE(ever_airborne_after_landing(loop));
}

TEST_CASE("the first navdata decides: flying under its own control, or anything else",
          "[proxy][safety]") {
  using ardrone::CtrlMajor;
  using ardrone::make_ctrl_state;
  {
    proxy::CommandControl cc({}, 0);
    CHECK_FALSE(cc.current(0).send_ref);                       // nothing known yet
    cc.on_navdata(1000, st::kFlying | st::kNavdataBootstrap);  // no demo option: not yet
    CHECK_FALSE(cc.current(0).send_ref);
    cc.on_navdata(2000, st::kFlying, make_ctrl_state(CtrlMajor::Hovering, 0));
    CHECK(cc.take_adopted_flying());
    CHECK_FALSE(cc.take_adopted_flying());
    CHECK(cc.current(st::kFlying).send_ref);
    CHECK(cc.current(st::kFlying).ref == kRefTakeOff);
    CHECK(cc.current(st::kFlying).pcmd_flag == 0);  // hover until a Command
  }
  const struct {
    uint32_t state;
    CtrlMajor major;
  } others[] = {{0, CtrlMajor::Landed},
                {st::kFlying, CtrlMajor::Landing},
                {st::kFlying, CtrlMajor::TakingOff},
                {st::kFlying | st::kComLost, CtrlMajor::Hovering},
                {st::kFlying | st::kEmergency, CtrlMajor::Hovering}};
  for (const auto& o : others) {
    CAPTURE(o.state, int(o.major));
    proxy::CommandControl cc({}, 0);
    cc.on_navdata(1000, o.state, make_ctrl_state(o.major, 0));
    CHECK_FALSE(cc.take_adopted_flying());
    CHECK_FALSE(cc.takeoff_bit());
    CHECK(cc.current(o.state).send_ref);
    CHECK(cc.current(o.state).ref == kRefLand);
  }
  {
    proxy::CommandControl cc({}, 0);  // a Land before any navdata: REF land at once
    cc.on_command(1000, command(CommandMode::Land), 0, false);
    CHECK(cc.current(0).send_ref);
    CHECK(cc.current(0).ref == kRefLand);
  }
}
