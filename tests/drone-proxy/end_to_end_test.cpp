// End to end with real processes: `tandem drone-sim` (UDP on 127.0.0.1, ephemeral ports)
// + the drone-proxy binary + a pty pair carrying the protocol, with this test as the
// controller on the pty master. The proxy is the native build, or whatever
// TANDEM_PROXY_CMD names (the armel build under qemu-arm -cpu arm926 for arm:...).
// Real time: generous deadlines on conditions, tolerant bounds on measured timings.
#include <pty.h>
#include <termios.h>

#include <poll.h>
#include <signal.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "../support/process.hpp"
#include "tandem/link.hpp"
#include "tandem/test/pty.hpp"

using namespace tandem;
using test::Process;
using Clock = std::chrono::steady_clock;

namespace {

std::vector<std::string> proxy_command() {
  return test::command_words("TANDEM_PROXY_CMD", TANDEM_PROXY_BIN);
}

using test::Pty;

// The controller side of the serial link.
struct Controller {
  explicit Controller(int fd_) : fd(fd_) {}
  int fd;
  Sender tx;
  Receiver rx;
  msg::NavState nav;
  bool have_nav = false;
  size_t navs = 0;
  std::vector<std::pair<Clock::time_point, msg::Heartbeat>> heartbeats;
  Clock::time_point last_cmd_sent{};

  void send(const msg::Command& c) {
    uint8_t buf[frame::kMaxEncoded];
    const uint8_t n = tx.encode(c, buf, sizeof buf);
    REQUIRE(::write(fd, buf, n) == n);
    last_cmd_sent = Clock::now();
  }
  void read_available() {
    uint8_t buf[512];
    ssize_t n;
    while ((n = ::read(fd, buf, sizeof buf)) > 0) {
      for (ssize_t i = 0; i < n; ++i) {
        if (!rx.push(buf[i])) continue;
        if (rx.id() == static_cast<uint8_t>(msg::MsgId::NavState) && rx.decode(nav)) {
          have_nav = true;
          ++navs;
        } else if (rx.id() == static_cast<uint8_t>(msg::MsgId::Heartbeat)) {
          msg::Heartbeat h;
          if (rx.decode(h)) heartbeats.emplace_back(Clock::now(), h);
        }
      }
    }
  }
  // Runs the link for up to `timeout_s`, sending `c` (if any) every 20 ms, until `done`.
  bool run(const msg::Command* c, double timeout_s, const std::function<bool()>& done) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    auto next = Clock::now();
    while (Clock::now() < end) {
      if (c && Clock::now() >= next) {
        send(*c);
        next += std::chrono::milliseconds(20);
      }
      pollfd p{fd, POLLIN, 0};
      ::poll(&p, 1, 10);
      read_available();
      if (done && done()) return true;
    }
    return done ? done() : true;
  }
};

msg::Command command(msg::CommandMode m, double roll = 0, double pitch = 0) {
  msg::Command c;
  c.mode = m;
  c.roll = CmdFraction::from_double(roll);
  c.pitch = CmdFraction::from_double(pitch);
  return c;
}

struct Rig {
  test::TempDir tmp{"e2e"};
  std::string dir = tmp.path;
  Pty pty;
  std::unique_ptr<Process> sim, proxy;
  std::string nav_port, at_port;

  void start_sim(const std::string& np = "0", const std::string& ap = "0") {
    sim = std::make_unique<Process>(
        std::vector<std::string>{TANDEM_CLI_BIN, "drone-sim", "--navdata-port", np, "--at-port", ap,
                                 "--seed", "7", "--log", dir + "/truth.csv"},
        dir + "/sim.log");
    const std::string line = sim->wait_for_line("listening", 10);
    REQUIRE(!line.empty());
    std::istringstream in(line);
    std::string w;
    while (in >> w) {
      if (w == "navdata") in >> nav_port;
      if (w == "at") in >> at_port;
    }
    REQUIRE(!nav_port.empty());
  }
  void start_proxy() {
    auto cmd = proxy_command();
    for (const char* a : {"--serial"})
      cmd.push_back(a);
    cmd.push_back(pty.path);
    for (const std::string& a :
         {std::string("--drone"), std::string("127.0.0.1"), std::string("--navdata-port"), nav_port,
          std::string("--at-port"), at_port, std::string("--verbose")})
      cmd.push_back(a);
    proxy = std::make_unique<Process>(cmd, dir + "/proxy.log");
  }
  ~Rig() {
    if (proxy) proxy->stop();
    if (sim) sim->stop();
    UNSCOPED_INFO("proxy log:\n"
                  << (proxy ? proxy->log() : "") << "\nsim log:\n"
                  << (sim ? sim->log() : ""));
  }
};

}  // namespace

TEST_CASE("take-off move hover and land then serial silence hovers and lands", "[e2e]") {
  Rig rig;
  rig.start_sim();
  rig.start_proxy();
  Controller ctl(rig.pty.master);
  using M = msg::CommandMode;
  const auto hover = command(M::Hover), trim = command(M::FlatTrim), up = command(M::TakeOff),
             land = command(M::Land), fwd = command(M::Move, 0, -0.5);

  REQUIRE(ctl.run(&hover, 20, [&] { return ctl.navs >= 5; }));
  CHECK_FALSE(ctl.nav.flags.has(msg::NavFlags::kFlying));
  CHECK(ctl.nav.ctrl_state == msg::CtrlState::Landed);
  ctl.run(&trim, 0.3, nullptr);

  REQUIRE(ctl.run(&up, 15, [&] {
    return ctl.nav.flags.has(msg::NavFlags::kFlying) && ctl.nav.altitude_mm.raw() > 600 &&
           ctl.nav.ctrl_state == msg::CtrlState::Hovering;
  }));
  CHECK(ctl.run(&fwd, 10, [&] { return ctl.nav.vx_mm_s.raw() > 500; }));
  CHECK(ctl.nav.ctrl_state == msg::CtrlState::Flying);
  CHECK(ctl.run(&hover, 15, [&] {
    return std::abs(ctl.nav.vx_mm_s.raw()) < 100 && ctl.nav.ctrl_state == msg::CtrlState::Hovering;
  }));
  REQUIRE(ctl.run(&land, 15, [&] {
    return !ctl.nav.flags.has(msg::NavFlags::kFlying) &&
           ctl.nav.ctrl_state == msg::CtrlState::Landed;
  }));

  // Fly again, then go quiet: the proxy must hover at 300 ms and land at 2 s.
  REQUIRE(ctl.run(&up, 15, [&] { return ctl.nav.ctrl_state == msg::CtrlState::Hovering; }));
  const auto silent_from = ctl.last_cmd_sent;
  const size_t hb0 = ctl.heartbeats.size();
  auto level_seen = [&](msg::FailsafeLevel l) -> double {
    for (size_t i = hb0; i < ctl.heartbeats.size(); ++i)
      if (ctl.heartbeats[i].second.failsafe == l)
        return std::chrono::duration<double>(ctl.heartbeats[i].first - silent_from).count();
    return -1;
  };
  REQUIRE(ctl.run(nullptr, 6, [&] { return level_seen(msg::FailsafeLevel::Land) >= 0; }));
  const double t_hover = level_seen(msg::FailsafeLevel::Hover);
  const double t_land = level_seen(msg::FailsafeLevel::Land);
  CHECK(t_hover >= 0.29);
  CHECK(t_hover <= 1.2);
  CHECK(t_land >= 1.99);
  CHECK(t_land <= 3.5);
  for (size_t i = hb0; i < ctl.heartbeats.size(); ++i)
    if (ctl.heartbeats[i].second.failsafe != msg::FailsafeLevel::None)
      CHECK(ctl.heartbeats[i].second.failsafe_cause == msg::FailsafeCause::SerialSilence);
  CHECK(ctl.run(nullptr, 15, [&] { return ctl.nav.ctrl_state == msg::CtrlState::Landed; }));
  CHECK(rig.proxy->log().find("failsafe land (serial-silence): no valid Command") !=
        std::string::npos);
  CHECK(rig.proxy->running());
}

TEST_CASE("the proxy re-handshakes when the emulator restarts", "[e2e]") {
  Rig rig;
  rig.start_sim();
  rig.start_proxy();
  Controller ctl(rig.pty.master);
  const auto hover = command(msg::CommandMode::Hover);
  REQUIRE(ctl.run(&hover, 20, [&] { return ctl.navs >= 30; }));  // 2 s of demo navdata
  const uint16_t seq_before = ctl.nav.navdata_seq;
  rig.sim->stop();
  ctl.run(&hover, 0.8, nullptr);  // the drone is gone for a while
  const size_t navs_gone = ctl.navs;
  rig.start_sim(rig.nav_port, rig.at_port);
  // The new drone's sequence starts again from 1: NavState with a lower number.
  REQUIRE(ctl.run(&hover, 20,
                  [&] { return ctl.navs >= navs_gone + 5 && ctl.nav.navdata_seq < seq_before; }));
  const std::string log = rig.proxy->log();
  size_t wakes = 0;
  for (size_t p = log.find("waking the drone"); p != std::string::npos;
       p = log.find("waking the drone", p + 1))
    ++wakes;
  CHECK(wakes >= 2);
  CHECK(log.find("streaming (demo navdata)", log.find("no navdata for")) != std::string::npos);
}

// The campaign's link faults: the emulator frozen (SIGSTOP) and killed mid-flight.
// Navdata loss shows as NavdataStale (hover from navdata_hover_ms = 300 ms, land from
// navdata_land_ms = 1 s), and the drone does not take off again until a new TakeOff.
TEST_CASE("emulator frozen or killed in flight: NavdataStale then land and no take-off by itself",
          "[e2e][safety]") {
  Rig rig;
  rig.start_sim();
  rig.start_proxy();
  Controller ctl(rig.pty.master);
  using M = msg::CommandMode;
  const auto hover = command(M::Hover), up = command(M::TakeOff), fwd = command(M::Move, 0, -0.3);
  REQUIRE(ctl.run(&hover, 20, [&] { return ctl.navs >= 5; }));
  auto hovering = [&] { return ctl.nav.ctrl_state == msg::CtrlState::Hovering; };
  auto landed = [&] {
    return !ctl.nav.flags.has(msg::NavFlags::kFlying) &&
           ctl.nav.ctrl_state == msg::CtrlState::Landed;
  };
  // Whether the drone left the ground while `c` was sent for `s` seconds.
  auto flew = [&](const msg::Command& c, double s) {
    bool up_seen = false;
    ctl.run(&c, s, [&] {
      up_seen = up_seen || ctl.nav.flags.has(msg::NavFlags::kFlying);
      return false;
    });
    return up_seen;
  };
  auto last_hb = [&] { return ctl.heartbeats.back().second; };
  REQUIRE(ctl.run(&up, 15, hovering));

  // Frozen for 3 s.
  size_t hb0 = ctl.heartbeats.size();
  ::kill(rig.sim->pid(), SIGSTOP);
  const auto frozen = Clock::now();
  ctl.run(&fwd, 3, nullptr);
  ::kill(rig.sim->pid(), SIGCONT);
  auto seen = [&](msg::FailsafeLevel l) -> double {
    for (size_t i = hb0; i < ctl.heartbeats.size(); ++i)
      if (ctl.heartbeats[i].second.failsafe == l &&
          ctl.heartbeats[i].second.failsafe_cause == msg::FailsafeCause::NavdataStale)
        return std::chrono::duration<double>(ctl.heartbeats[i].first - frozen).count();
    return -1;
  };
  const double t_hover = seen(msg::FailsafeLevel::Hover), t_land = seen(msg::FailsafeLevel::Land);
  std::printf("emulator frozen: Heartbeat NavdataStale hover %.3f s, land %.3f s after SIGSTOP\n",
              t_hover, t_land);
  CHECK(t_hover >= 0.2);
  CHECK(t_hover <= 1.0);
  CHECK(t_land >= 0.9);
  CHECK(t_land <= 2.0);
  const auto cont = Clock::now();
  REQUIRE(ctl.run(&fwd, 20, landed));
  std::printf("emulator frozen: landed %.2f s after SIGCONT\n",
              std::chrono::duration<double>(Clock::now() - cont).count());
  CHECK_FALSE(flew(fwd, 4));
  CHECK(last_hb().failsafe == msg::FailsafeLevel::Land);
  CHECK(last_hb().failsafe_cause == msg::FailsafeCause::NavdataStale);

  // A new TakeOff flies; then the emulator is killed and restarted 1.5 s later.
  REQUIRE(ctl.run(&up, 20, hovering));
  CHECK(last_hb().failsafe == msg::FailsafeLevel::None);
  rig.sim->stop();
  ctl.run(&hover, 1.5, nullptr);
  const size_t navs_gone = ctl.navs;
  rig.start_sim(rig.nav_port, rig.at_port);
  REQUIRE(ctl.run(&hover, 20, [&] { return ctl.navs >= navs_gone + 5; }));
  CHECK_FALSE(flew(hover, 5));
  CHECK(last_hb().failsafe == msg::FailsafeLevel::Land);
  CHECK(last_hb().failsafe_cause == msg::FailsafeCause::NavdataStale);
  CHECK(rig.proxy->running());
}

TEST_CASE("bad arguments and an unopenable device give clear errors", "[e2e]") {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const Case cases[] = {
      {{"--serial", "/nonexistent/tty"}, "cannot open /nonexistent/tty"},
      {{"--serial", "/dev/null"}, "/dev/null is not a serial port"},
      {{"--serial", "/dev/null", "--drone", "drone.local"}, "not a numeric IPv4 address"},
      {{"--drone", "127.0.0.1"}, "--serial DEV is required"},
      {{"--serial", "/dev/null", "--baud", "1234"}, "unsupported --baud"},
      {{"--serial", "/dev/null", "--config", "/nonexistent/proxy.conf"},
       "cannot read config /nonexistent/proxy.conf"},
      {{"--serial", "/dev/null", "--config", "/tmp"},
       "cannot read config /tmp: not a regular file"},
  };
  for (const Case& c : cases) {
    auto cmd = proxy_command();
    cmd.insert(cmd.end(), c.args.begin(), c.args.end());
    std::string out;
    const int status = test::run_command(cmd, &out, 30);
    CAPTURE(out);
    CHECK(status == 2);
    CHECK(out.find(c.message) != std::string::npos);
  }
  // A config file with a bad line: named with its line number, nothing started.
  test::TempDir tmp("args");
  const std::string conf = tmp.path + "/proxy.conf";
  {
    std::ofstream f(conf);
    f << "rate = 50\nmax_roll = 2\n";
  }
  {
    auto cmd = proxy_command();
    for (const std::string& a :
         {std::string("--serial"), std::string("/dev/null"), std::string("--config"), conf})
      cmd.push_back(a);
    std::string out;
    CHECK(test::run_command(cmd, &out, 30) == 2);
    CHECK(out.find("bad configuration: max_roll/max_pitch/max_gaz/max_yaw must be in [0, 1]") !=
          std::string::npos);
  }
  auto cmd = proxy_command();
  cmd.push_back("--help");
  std::string out;
  CHECK(test::run_command(cmd, &out, 30) == 0);
  CHECK(out.find("usage: drone-proxy --serial DEV") != std::string::npos);
}
