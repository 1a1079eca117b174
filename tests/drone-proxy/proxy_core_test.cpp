// The proxy core in simulated time against the emulator core: handshake, forwarding,
// Command -> AT, failsafe timings, re-handshake; and its parts on crafted input.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>

#include "closed_loop.hpp"
#include "tandem/ardrone/navdata_writer.hpp"
#include "tandem/proxy/proxy_args.hpp"

using namespace tandem;
using msg::CommandMode;
using test::ClosedLoop;
using test::command;
using test::flying_loop;
namespace st = ardrone::state;

namespace {
std::vector<ardrone::AtCommand> parse_all(const std::vector<test::TimedAt>& at, size_t from = 0) {
  std::vector<ardrone::AtCommand> out;
  for (size_t i = from; i < at.size(); ++i) {
    size_t errors = 0;
    auto cmds = ardrone::parse_at_datagram(at[i].text, &errors);
    REQUIRE(errors == 0);
    out.insert(out.end(), cmds.begin(), cmds.end());
  }
  return out;
}

}  // namespace

TEST_CASE("handshake: wake-up, navdata_demo, ACK, CTRL, options, then demo NavState", "[proxy]") {
  ClosedLoop loop;
  loop.run(1.5);
  CHECK(loop.proxy().navdata().state() == proxy::LinkState::Streaming);
  REQUIRE(loop.drone().config_value("general:navdata_demo"));
  CHECK(*loop.drone().config_value("general:navdata_demo") == "TRUE");
  CHECK(*loop.drone().config_value("general:navdata_options") == "3");  // demo | time
  // The handshake as the drone saw it, in order.
  std::vector<std::string> seen;
  for (const auto& c : parse_all(loop.at))
    if (c.name == "CONFIG" || c.name == "CTRL")
      seen.push_back(c.name == "CONFIG" ? c.str_arg(0) : "CTRL" + std::to_string(c.int_arg(0)));
  REQUIRE(seen.size() >= 4);
  CHECK(seen[0] == "general:navdata_demo");
  CHECK(seen[1] == "CTRL5");
  CHECK(seen[2] == "general:navdata_options");
  CHECK(seen[3] == "CTRL5");
  // NavState at the demo rate, with the drone's clock.
  REQUIRE(loop.navs.size() >= 10);
  const auto& last = loop.navs.back().nav;
  CHECK_FALSE(last.flags.has(msg::NavFlags::kTimeFromProxy));
  CHECK(last.ctrl_state == msg::CtrlState::Landed);
  CHECK(last.battery_pct.raw() >= 99);
  const double span = (loop.navs.back().t_us - loop.navs[loop.navs.size() - 10].t_us) / 1e6;
  CHECK(9 / span == Approx(15).margin(1));
  // Drone time is unwrapped and increasing.
  for (size_t i = 1; i < loop.navs.size(); ++i)
    CHECK(loop.navs[i].nav.drone_time_us.raw() > loop.navs[i - 1].nav.drone_time_us.raw());
}

TEST_CASE("take-off, move, hover and land through Command frames", "[proxy]") {
  ClosedLoop loop = flying_loop();
  const auto& nav = loop.navs.back().nav;
  CHECK(nav.flags.has(msg::NavFlags::kFlying));
  CHECK(nav.altitude_mm.raw() == Approx(850).margin(150));
  // Move: pitch -0.5 (nose down) flies forward, body vx > 0.
  const auto fwd = command(CommandMode::Move, 0, -0.5, 0, 0);
  loop.run(2.0, &fwd);
  CHECK(loop.navs.back().nav.vx_mm_s.raw() > 800);
  CHECK(loop.drone().model().truth().vx_m_s > 0.8);
  // Hover: the drone's own hover brakes.
  const auto hover = command(CommandMode::Hover);
  loop.run(5.0, &hover);
  CHECK(std::abs(loop.drone().model().truth().vx_m_s) < 0.05);
  CHECK(loop.navs.back().nav.ctrl_state == msg::CtrlState::Hovering);
  // Land.
  const auto land = command(CommandMode::Land);
  loop.run(4.0, &land);
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Landed);
  CHECK_FALSE(loop.navs.back().nav.flags.has(msg::NavFlags::kFlying));
}

TEST_CASE("AT stream: increasing sequence, base bits, <= 1024 bytes, every 30 ms", "[proxy]") {
  ClosedLoop loop = flying_loop();
  const auto fwd = command(CommandMode::Move, 0.2, -0.3, 0.1, -0.4);
  loop.run(1.0, &fwd, 100);  // a slow controller: the proxy fills in every 30 ms
  uint32_t last = 0;
  for (const auto& c : parse_all(loop.at)) {
    CHECK(c.seq > last);
    last = c.seq;
    if (c.name == "REF") CHECK((static_cast<uint32_t>(c.int_arg(0)) & 0x11540000u) == 0x11540000u);
  }
  uint64_t max_gap = 0;
  for (size_t i = 1; i < loop.at.size(); ++i) {
    CHECK(loop.at[i].text.size() <= 1024);
    max_gap = std::max(max_gap, loop.at[i].t_us - loop.at[i - 1].t_us);
  }
  CHECK(max_gap <= 30000);
  // The last PCMD carries the commanded fractions as IEEE-754 bit patterns.
  const auto cmds = parse_all(loop.at, loop.at.size() - 1);
  REQUIRE(cmds.size() >= 2);
  const auto& pcmd = cmds.back();
  REQUIRE(pcmd.name == "PCMD");
  CHECK(pcmd.int_arg(0) == 1);
  CHECK(ardrone::at_float_value(pcmd.int_arg(1)) == Approx(0.2).margin(1e-4));
  CHECK(ardrone::at_float_value(pcmd.int_arg(2)) == Approx(-0.3).margin(1e-4));
  CHECK(ardrone::at_float_value(pcmd.int_arg(3)) == Approx(0.1).margin(1e-4));
  CHECK(ardrone::at_float_value(pcmd.int_arg(4)) == Approx(-0.4).margin(1e-4));
  CHECK(cmds[cmds.size() - 2].name == "REF");
  CHECK(cmds[cmds.size() - 2].int_arg(0) == 290718208);
}

TEST_CASE("serial silence: hover at 300 ms, land at 2 s, each reported", "[proxy][failsafe]") {
  ClosedLoop loop = flying_loop();
  const uint64_t silent_from = loop.last_command_us();
  const size_t hb0 = loop.heartbeats.size();
  loop.run(3.0);
  std::vector<test::TimedHeartbeat> changes;
  msg::FailsafeLevel level = msg::FailsafeLevel::None;
  for (size_t i = hb0; i < loop.heartbeats.size(); ++i) {
    if (loop.heartbeats[i].hb.failsafe != level) {
      changes.push_back(loop.heartbeats[i]);
      level = loop.heartbeats[i].hb.failsafe;
    }
  }
  REQUIRE(changes.size() == 2);
  CHECK(changes[0].hb.failsafe == msg::FailsafeLevel::Hover);
  CHECK(changes[0].hb.failsafe_cause == msg::FailsafeCause::SerialSilence);
  CHECK(changes[0].t_us - silent_from == Approx(300000).margin(2000));
  CHECK(changes[1].hb.failsafe == msg::FailsafeLevel::Land);
  CHECK(changes[1].t_us - silent_from == Approx(2000000).margin(2000));
  CHECK(loop.texts.size() >= 2);
  // What the drone got: PCMD flag 0 from 300 ms, REF without take-off from 2 s.
  bool hover_seen = false, land_seen = false;
  for (const auto& a : loop.at) {
    if (a.t_us < silent_from) continue;
    for (const auto& c : ardrone::parse_at_datagram(a.text, nullptr)) {
      const uint64_t dt = a.t_us - silent_from;
      if (c.name == "PCMD" && dt >= 301000) {
        CHECK(c.int_arg(0) == 0);
        hover_seen = true;
      }
      if (c.name == "REF" && dt < 2000000) CHECK(c.int_arg(0) == 290718208);
      if (c.name == "REF" && dt >= 2001000) {
        CHECK(c.int_arg(0) == 290717696);
        land_seen = true;
      }
    }
  }
  CHECK(hover_seen);
  CHECK(land_seen);
  loop.run(3.0);
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Landed);
  // A valid Command ends the failsafe, but only TakeOff flies again.
  const auto move = command(CommandMode::Move, 0, -1, 0, 0);
  loop.run(1.0, &move);
  CHECK(loop.proxy().control().failsafe() == msg::FailsafeLevel::None);
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Landed);
}

TEST_CASE("a drone restart is noticed and the proxy re-handshakes", "[proxy]") {
  ClosedLoop loop;
  const auto hover = command(CommandMode::Hover);
  loop.run(1.5, &hover);
  REQUIRE(loop.proxy().navdata().state() == proxy::LinkState::Streaming);
  const uint32_t handshakes = loop.proxy().navdata().stats().handshakes;
  loop.restart_drone();
  const size_t navs_before = loop.navs.size();
  loop.run(2.5, &hover);
  CHECK(loop.proxy().navdata().stats().handshakes == handshakes + 1);
  CHECK(loop.proxy().navdata().state() == proxy::LinkState::Streaming);
  CHECK(*loop.drone().config_value("general:navdata_demo") == "TRUE");
  REQUIRE(loop.navs.size() > navs_before + 5);
  CHECK(loop.navs.back().nav.navdata_seq < 100);  // the new drone's sequence
}

TEST_CASE("a silent drone is woken again until it answers", "[proxy]") {
  ClosedLoop loop;
  loop.set_drone_reachable(false);
  loop.run(1.0);
  CHECK(loop.proxy().navdata().state() == proxy::LinkState::Waking);
  loop.set_drone_reachable(true);
  loop.run(1.0);
  CHECK(loop.proxy().navdata().state() == proxy::LinkState::Streaming);
}

TEST_CASE("full navdata at 200 Hz is decimated to 100 Hz, or forwarded whole with rate 0",
          "[proxy]") {
  for (double rate : {100.0, 0.0}) {
    proxy::ProxyConfig pc;
    pc.navdata_demo = false;
    pc.rate_hz = rate;
    ClosedLoop loop(pc);
    const auto hover = command(CommandMode::Hover);
    loop.run(1.0, &hover);
    REQUIRE(*loop.drone().config_value("general:navdata_demo") == "FALSE");
    const size_t n0 = loop.navs.size(), p0 = loop.navdata_packets;
    loop.run(2.0, &hover);
    const double pkt_hz = (loop.navdata_packets - p0) / 2.0;
    const double nav_hz = (loop.navs.size() - n0) / 2.0;
    CAPTURE(rate);
    CHECK(pkt_hz == Approx(200).margin(2));
    CHECK(nav_hz == Approx(rate > 0 ? 100 : 200).margin(2));
  }
}

TEST_CASE("decimation keeps 100 Hz on average with jittered and bunched 200 Hz input", "[proxy]") {
  proxy::ProxyConfig pc;
  proxy::ProxyCore core(pc, 0);
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> jitter(0, 4000);  // us, up to 80 % of the period
  size_t frames = 0;
  const int n = 4000;
  for (int k = 1; k <= n; ++k) {
    // Every 50th packet is held back and arrives together with the next one.
    const uint64_t t = 1000000 + static_cast<uint64_t>(k) * 5000 +
                       static_cast<uint64_t>(k % 50 == 0 ? 4999 : jitter(rng));
    ardrone::NavdataWriter w(0, static_cast<uint32_t>(k), 1);
    w.demo({});
    w.time(ardrone::TimeOption::from_us(t));
    const auto p = w.finish();
    core.on_navdata_datagram(t, p.data(), p.size());
    size_t len = 0;
    while (core.serial_out().peek(&len)) {
      uint64_t rx = 0;
      frames += core.serial_out().consume(len, &rx) ? 1 : 0;
    }
  }
  CHECK(frames >= n / 2 * 97 / 100);
  CHECK(frames <= n / 2 + 1);
  CHECK(core.stats().navstate_decimated == n - frames);
}

TEST_CASE("commanded values are clamped to the configured limits", "[proxy]") {
  proxy::ProxyConfig pc;
  pc.max_roll = 0.5;
  pc.max_yaw = 0.25;
  ClosedLoop loop(pc);
  const auto c = command(CommandMode::Move, 1.0, -0.9, 0.3, -1.0);
  loop.run(0.1, &c);
  const auto cmds = parse_all(loop.at, loop.at.size() - 1);
  const auto& pcmd = cmds.back();
  REQUIRE(pcmd.name == "PCMD");
  CHECK(ardrone::at_float_value(pcmd.int_arg(1)) == Approx(0.5));
  CHECK(ardrone::at_float_value(pcmd.int_arg(2)) == Approx(-0.9).margin(1e-4));
  CHECK(ardrone::at_float_value(pcmd.int_arg(4)) == Approx(-0.25));
}

TEST_CASE("emergency: REF bit 8 until the drone reports it, then plain", "[proxy]") {
  ClosedLoop loop = flying_loop();
  const auto e = command(CommandMode::Emergency);
  const size_t from = loop.at.size();
  loop.run(1.0, &e);
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Emergency);
  CHECK(loop.navs.back().nav.flags.has(msg::NavFlags::kEmergency));
  const auto cmds = parse_all(loop.at, from);
  CHECK(cmds.front().name == "REF");
  CHECK(cmds.front().int_arg(0) == 290717952);
  const auto& last_ref = cmds[cmds.size() - 2];
  CHECK(last_ref.int_arg(0) == 290717696);
  // Reset on the ground (after the fall).
  loop.run(2.0, &e);
  const auto r = command(CommandMode::ResetEmergency);
  loop.run(1.0, &r);
  CHECK(loop.drone().model().truth().phase == sim::FlightPhase::Landed);
  CHECK_FALSE(loop.navs.back().nav.flags.has(msg::NavFlags::kEmergency));
}

TEST_CASE("flat trim goes out once per request, and is refused while flying", "[proxy]") {
  ClosedLoop loop;
  loop.run(1.0);
  const auto trim = command(CommandMode::FlatTrim);
  size_t from = loop.at.size();
  loop.send(trim);
  loop.run(0.2);
  size_t ftrims = 0;
  for (const auto& c : parse_all(loop.at, from))
    ftrims += c.name == "FTRIM";
  CHECK(ftrims == 1);
  CHECK(loop.drone().model().trimmed());
  ClosedLoop air = flying_loop();
  from = air.at.size();
  air.send(trim);
  air.run(0.2);
  for (const auto& c : parse_all(air.at, from))
    CHECK(c.name != "FTRIM");
  CHECK(air.proxy().control().refused() == 1);
}

TEST_CASE("navdata client: stale and duplicate packets dropped, watchdog resets tracking",
          "[proxy]") {
  proxy::ProxyConfig pc;
  proxy::NavdataClient client(pc, 0);
  auto packet = [](uint32_t state, uint32_t seq, uint64_t time_us) {
    ardrone::NavdataWriter w(state, seq, 1);
    w.demo({});
    w.time(ardrone::TimeOption::from_us(time_us));
    return w.finish();
  };
  auto feed = [&](uint64_t t, const std::vector<uint8_t>& p) {
    return client.on_datagram(t, p.data(), p.size());
  };
  CHECK(feed(1000, packet(0, 10, 2047000000)) != nullptr);
  CHECK(feed(2000, packet(0, 10, 2047000000)) == nullptr);  // duplicate
  CHECK(feed(3000, packet(0, 9, 2047000000)) == nullptr);   // stale
  CHECK(client.stats().stale == 2);
  // Time wraps at 2048 s: the unwrapped clock keeps counting.
  const auto* a = feed(4000, packet(0, 11, 2048000000ull + 500000));
  REQUIRE(a);
  REQUIRE(a->has_drone_time);
  CHECK(a->drone_time_us == 2048000000ull + 500000);
  // The com-watchdog bit restarts sequence tracking and asks for AT*COMWDG.
  client.take_at_requests();
  CHECK(feed(5000, packet(st::kComWatchdog, 3, 2048600000ull)) != nullptr);
  const auto req = client.take_at_requests();
  CHECK(std::any_of(req.begin(), req.end(), [](const proxy::AtRequest& r) {
    return r.kind == proxy::AtRequest::Kind::Comwdg;
  }));
  CHECK(feed(6000, packet(0, 4, 2048700000ull)) != nullptr);
  // Corrupt packets are counted by cause.
  auto bad = packet(0, 5, 0);
  bad[30] ^= 1;
  CHECK(feed(7000, bad) == nullptr);
  CHECK(client.stats()
            .rejected_by_cause[static_cast<size_t>(ardrone::NavdataError::ChecksumMismatch)] == 1);
}

TEST_CASE("serial garbage and bad frames do not count as Commands", "[proxy][failsafe]") {
  ClosedLoop loop = flying_loop();
  const uint64_t silent_from = loop.last_command_us();
  // Kernel console text and a corrupted Command frame, 50 times a second.
  const char text[] = "[  12.3] usb 1-1: new device\r\n";
  for (int i = 0; i < 25; ++i) {
    loop.send_bytes(reinterpret_cast<const uint8_t*>(text), sizeof text - 1);
    uint8_t buf[frame::kMaxEncoded];
    Sender s;
    const uint8_t n = s.encode(command(CommandMode::Move, 0, -1, 0, 0), buf, sizeof buf);
    buf[n / 2] ^= 0x40;
    loop.send_bytes(buf, n);
    loop.run(0.02);
  }
  CHECK(loop.proxy().control().failsafe() == msg::FailsafeLevel::Hover);
  CHECK(loop.proxy().serial_in().errors() > 0);
  CHECK(loop.now_us() - silent_from > 300000);
}

TEST_CASE("serial queue: newest NavState wins, other frames bounded, drops counted", "[proxy]") {
  proxy::SerialOutQueue q;
  const uint8_t a[3] = {0, 1, 0}, b[3] = {0, 2, 0}, c[3] = {0, 3, 0}, h[3] = {0, 9, 0};
  q.push_navstate(a, 3, 1);
  q.push_navstate(b, 3, 2);
  q.push_navstate(c, 3, 3);
  q.push_other(h, 3);
  CHECK(q.dropped_navstate() == 2);
  size_t n = 0;
  const uint8_t* p = q.peek(&n);
  REQUIRE(n == 3);
  CHECK(p[1] == 9);  // Heartbeat/Text first
  uint64_t rx = 0;
  CHECK_FALSE(q.consume(3, &rx));
  p = q.peek(&n);
  CHECK(p[1] == 3);                // the newest NavState
  CHECK_FALSE(q.consume(1, &rx));  // a partial write keeps the frame in flight
  q.push_navstate(a, 3, 4);
  p = q.peek(&n);
  CHECK(n == 2);
  CHECK(q.consume(2, &rx));
  CHECK(rx == 3);
  for (int i = 0; i < 20; ++i)
    q.push_other(h, 3);
  CHECK(q.dropped_other() == 20 - proxy::SerialOutQueue::kOtherCapacity);
}

TEST_CASE("config file and command line parsing", "[proxy][config]") {
  proxy::ProxyConfig c;
  const auto errors = proxy::parse_config_text(c,
                                               "# limits\n"
                                               "rate = 50\n"
                                               "max_roll = 0.5  # half tilt\n"
                                               "navdata = full\n"
                                               "drone.control:altitude_max = 2500\n"
                                               "bogus = 1\n"
                                               "max_gaz = lots\n"
                                               "no equals sign\n");
  CHECK(c.rate_hz == 50);
  CHECK(c.max_roll == 0.5);
  CHECK_FALSE(c.navdata_demo);
  REQUIRE(c.drone_config.size() == 1);
  CHECK(c.drone_config[0].first == "control:altitude_max");
  REQUIRE(errors.size() == 3);
  CHECK(errors[0] == "line 6: unknown key 'bogus'");
  CHECK(errors[1].rfind("line 7: bad value 'lots'", 0) == 0);
  CHECK(errors[2] == "line 8: expected key = value");
  CHECK(proxy::is_common_config_key("general:navdata_demo"));
  CHECK_FALSE(proxy::is_common_config_key("control:euler_angle_max"));

  proxy::ProxyArgs a;
  const char* ok[] = {"drone-proxy",         "--serial", "/dev/ttyO3", "--drone",  "127.0.0.1",
                      "--navdata-port=6554", "--rate",   "0",          "--verbose"};
  CHECK(proxy::parse_proxy_args(9, ok, &a) == "");
  CHECK(a.serial == "/dev/ttyO3");
  CHECK(a.navdata_port == 6554);
  CHECK(a.at_port == 5556);
  CHECK(a.baud == 115200);
  CHECK(a.rate_given);
  CHECK(a.rate_hz == 0);
  CHECK(a.verbose);
  struct Bad {
    std::vector<const char*> argv;
    const char* message;
  };
  const Bad bad[] = {
      {{"p"}, "--serial DEV is required"},
      {{"p", "--serial", "x", "--drone", "drone.local"},
       "--drone 'drone.local' is not a numeric IPv4 address (no name lookups)"},
      {{"p", "--serial", "x", "--drone", "256.1.1.1"},
       "--drone '256.1.1.1' is not a numeric IPv4 address (no name lookups)"},
      {{"p", "--serial", "x", "--baud", "123"}, "unsupported --baud '123'"},
      {{"p", "--serial", "x", "--at-port", "0"}, "bad --at-port '0' (1..65535)"},
      {{"p", "--serial", "x", "--rate", "-1"}, "bad --rate '-1' (0..1000 Hz, 0: every packet)"},
      {{"p", "--serial"}, "--serial needs a value"},
      {{"p", "--fly"}, "unknown argument '--fly'"},
  };
  for (const Bad& b : bad) {
    proxy::ProxyArgs x;
    CHECK(proxy::parse_proxy_args(static_cast<int>(b.argv.size()), b.argv.data(), &x) == b.message);
  }
  CHECK(proxy::is_ipv4_literal("192.168.1.1"));
  CHECK_FALSE(proxy::is_ipv4_literal("1.2.3"));
  CHECK_FALSE(proxy::is_ipv4_literal("1.2.3.4."));
}
