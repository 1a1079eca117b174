// tandem send / tandem monitor on plain pty pairs (openpty, and socat's as a user would
// make one), through a /dev/pts/N name and through a symlink to it: no shim, no preload.
#include <unistd.h>

#include <poll.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <sstream>
#include <vector>

#include "../support/process.hpp"
#include "tandem/link.hpp"
#include "tandem/serial/message_text.hpp"
#include "tandem/test/pty.hpp"

using namespace tandem;

using Pty = test::Pty;

TEST_CASE("Command construction and message text", "[serial-tools]") {
  using M = msg::CommandMode;
  const std::pair<const char*, M> actions[] = {{"takeoff", M::TakeOff},
                                               {"land", M::Land},
                                               {"hover", M::Hover},
                                               {"emergency", M::Emergency},
                                               {"reset-emergency", M::ResetEmergency},
                                               {"ftrim", M::FlatTrim},
                                               {"move", M::Move}};
  for (const auto& [name, mode] : actions)
    CHECK(serial::make_command(name, 0, 0, 0, 0).mode == mode);
  const auto m = serial::make_command("move", 0.5, -0.25, 1.0, -1.0);
  CHECK(m.roll.raw() == 16384);
  CHECK(m.pitch.raw() == -8192);
  CHECK(m.gaz.raw() == 32767);  // saturates just below +1
  CHECK(m.yaw_rate.raw() == -32768);
  CHECK_THROWS_AS(serial::make_command("flip", 0, 0, 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(serial::make_command("move", 1.5, 0, 0, 0), std::invalid_argument);

  msg::NavState n;
  n.altitude_mm = Millimetres16::from_int(812);
  n.flags.set(msg::NavFlags::kFlying, true);
  n.ctrl_state = msg::CtrlState::Hovering;
  uint8_t p[64];
  const uint8_t len = msg::encode_payload(n, p, sizeof p);
  const std::string text = serial::message_text(static_cast<uint8_t>(msg::MsgId::NavState), p, len);
  CHECK(text.rfind("NavState drone_time_us=0us", 0) == 0);
  CHECK(text.find("flags=Flying") != std::string::npos);
  CHECK(text.find("ctrl_state=Hovering") != std::string::npos);
  CHECK(text.find("altitude_mm=812mm") != std::string::npos);
  CHECK(serial::message_text(200, p, 0) == "? id=200");
}

TEST_CASE("a plain pty opens without a shim, a missing port is named", "[serial-tools]") {
  Pty pty;
  std::string out;
  const int rc = test::run_command(
      {TANDEM_CLI_BIN, "send", "--serial", pty.path, "hover", "--duration", "0"}, &out);
  CAPTURE(out);
  CHECK(rc == 0);
  CHECK(out.find("sent 1 x Command mode=Hover") != std::string::npos);
  CHECK(test::run_command({TANDEM_CLI_BIN, "send", "--serial", "/nonexistent/tty", "hover"},
                          &out) == 1);
  CHECK(out.find("tandem send: cannot open /nonexistent/tty: No such file or directory") !=
        std::string::npos);
  CHECK(test::run_command({TANDEM_CLI_BIN, "send", "--serial", "/dev/null", "hover"}, &out) == 1);
  CHECK(out.find("/dev/null is not a serial port") != std::string::npos);
  CHECK(test::run_command({TANDEM_CLI_BIN, "send", "--serial", pty.path, "--baud", "1234", "hover"},
                          &out) == 2);
  CHECK(out.find("unsupported baud rate 1234") != std::string::npos);
}

TEST_CASE("tandem send writes Command frames at the requested rate", "[serial-tools]") {
  Pty pty;
  std::string out;
  // Through a symlink, as with socat's link= option.
  test::TempDir tmp("send");
  const std::string dir = tmp.path;
  const std::string link = dir + "/ttyDRONE";
  REQUIRE(::symlink(pty.path.c_str(), link.c_str()) == 0);
  const int rc = test::run_command({TANDEM_CLI_BIN, "send", "--serial", link, "move", "--roll",
                                    "0.5", "--yaw", "-0.25", "--duration", "0.2", "--rate", "50"},
                                   &out, 30);
  CAPTURE(out);
  REQUIRE(rc == 0);
  Receiver rx;
  size_t commands = 0;
  uint8_t buf[1024];
  ssize_t n;
  while ((n = ::read(pty.master, buf, sizeof buf)) > 0) {
    for (ssize_t i = 0; i < n; ++i) {
      msg::Command c;
      if (rx.push(buf[i]) && rx.decode(c)) {
        ++commands;
        CHECK(c.mode == msg::CommandMode::Move);
        CHECK(c.roll.raw() == 16384);
        CHECK(c.yaw_rate.raw() == -8192);
      }
    }
  }
  CHECK(commands >= 8);
  CHECK(commands <= 12);
  CHECK(rx.errors() == 0);
  CHECK(out.find("sent " + std::to_string(commands) + " x Command mode=Move") != std::string::npos);
  ::unlink(link.c_str());
  CHECK(test::run_command({TANDEM_CLI_BIN, "send", "--serial", pty.path, "move", "--roll", "2"},
                          &out) != 0);
}

TEST_CASE("tandem monitor prints one line per frame and the error counters", "[serial-tools]") {
  Pty pty;
  test::TempDir tmp("monitor");
  const std::string dir = tmp.path;
  test::Process mon({TANDEM_CLI_BIN, "monitor", "--serial", pty.path, "--count", "6", "--duration",
                     "20", "--stats-every", "0"},
                    dir + "/out.txt");
  Sender tx;
  msg::Heartbeat hb;
  hb.node = msg::NodeId::Proxy;
  hb.protocol_version = msg::kProtocolVersion;
  msg::NavState nav;
  nav.battery_pct = Percent8::from_int(64);
  // Console noise and a corrupted frame between good ones, until the monitor has 6.
  REQUIRE(test::wait_until(
      [&] {
        uint8_t f[frame::kMaxEncoded];
        const char noise[] = "[ 5.1] ttyO3: console\r\n";
        (void)!::write(pty.master, noise, sizeof noise - 1);
        uint8_t n = tx.encode(hb, f, sizeof f);
        f[3] ^= 0x10;
        (void)!::write(pty.master, f, n);
        n = tx.encode(nav, f, sizeof f);
        (void)!::write(pty.master, f, n);
        pollfd p{pty.master, POLLIN, 0};
        ::poll(&p, 1, 50);
        return !mon.running();
      },
      25));
  CHECK(mon.status() == 0);
  const std::string out = mon.log();
  CAPTURE(out);
  size_t lines = 0;
  for (size_t p = out.find(" NavState drone_time_us="); p != std::string::npos;
       p = out.find(" NavState drone_time_us=", p + 1))
    ++lines;
  CHECK(lines == 6);
  CHECK(out.find("battery_pct=64%") != std::string::npos);
  CHECK(out.find("# frames 6 ok, errors") != std::string::npos);
  CHECK(out.find("crc 0,") == std::string::npos);  // the corrupted frames were counted
}

namespace {
// A NavState frame with a given battery level, as a drone-proxy would send it.
std::vector<uint8_t> nav_frame(Sender& tx, int battery_pct) {
  msg::NavState nav;
  nav.battery_pct = Percent8::from_int(battery_pct);
  nav.altitude_mm = Millimetres16::from_int(812);
  uint8_t f[frame::kMaxEncoded];
  const uint8_t n = tx.encode(nav, f, sizeof f);
  return {f, f + n};
}

// Feeds NavState frames (battery 64 %) and a Heartbeat into `pty` until `mon` exits.
bool feed_until_done(Pty& pty, test::Process& mon) {
  Sender tx;
  msg::Heartbeat hb;
  hb.node = msg::NodeId::Proxy;
  return test::wait_until(
      [&] {
        uint8_t f[frame::kMaxEncoded];
        const uint8_t n = tx.encode(hb, f, sizeof f);
        (void)!::write(pty.master, f, n);
        const auto nav = nav_frame(tx, 64);
        (void)!::write(pty.master, nav.data(), nav.size());
        pollfd p{pty.master, POLLIN, 0};
        ::poll(&p, 1, 50);
        return !mon.running();
      },
      25);
}

size_t count_of(const std::string& s, const std::string& needle) {
  size_t n = 0;
  for (size_t p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1))
    ++n;
  return n;
}

std::vector<std::string> lines_starting(const std::string& text, char first) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] == first) out.push_back(line);
  return out;
}
}  // namespace

TEST_CASE("tandem monitor discards and reports what was queued before it opened",
          "[serial-tools]") {
  Pty pty;
  Sender tx;
  // A stale frame (battery 11 %) waiting in the port from before the monitor started.
  const auto stale = nav_frame(tx, 11);
  REQUIRE(::write(pty.master, stale.data(), stale.size()) == ssize_t(stale.size()));
  test::TempDir tmp("stale");
  test::Process mon({TANDEM_CLI_BIN, "monitor", "--serial", pty.path, "--count", "2", "--duration",
                     "20", "--stats-every", "0", "--message", "NavState"},
                    tmp.path + "/out.txt");
  REQUIRE(!mon.wait_for_line("stale bytes discarded", 10).empty());  // then the live frames
  REQUIRE(feed_until_done(pty, mon));
  CHECK(mon.status() == 0);
  const std::string out = mon.log();
  CAPTURE(out);
  CHECK(out.find("# " + pty.path + " at 115200 baud: " + std::to_string(stale.size()) +
                 " stale bytes discarded on open") != std::string::npos);
  CHECK(out.find("battery_pct=11%") == std::string::npos);
  CHECK(out.find("battery_pct=64%") != std::string::npos);
  CHECK(out.find(" Heartbeat ") == std::string::npos);  // --message NavState
}

TEST_CASE("tandem monitor --json and --csv: one record per message, comments on stderr",
          "[serial-tools]") {
  Pty pty;
  test::TempDir tmp("formats");
  {
    test::Process mon({TANDEM_CLI_BIN, "monitor", "--port", pty.path, "--count", "3", "--duration",
                       "20", "--json"},
                      tmp.path + "/json.txt");
    REQUIRE(feed_until_done(pty, mon));
    CHECK(mon.status() == 0);
    const auto records = lines_starting(mon.log(), '{');
    CAPTURE(mon.log());
    REQUIRE(records.size() == 3);
    bool nav = false;
    for (const auto& r : records) {
      CHECK(r.rfind("{\"t_s\":", 0) == 0);
      if (r.find("\"msg\":\"NavState\"") == std::string::npos) continue;
      nav = true;
      CHECK(r.find("\"battery_pct\":64") != std::string::npos);
      CHECK(r.find("\"altitude_mm\":812") != std::string::npos);
    }
    CHECK(nav);
    CHECK(lines_starting(mon.log(), '#').size() >= 2);  // the open note and the counters
  }
  test::Process mon(
      {TANDEM_CLI_BIN, "monitor", "-P", pty.path, "--count", "2", "--duration", "20", "--csv"},
      tmp.path + "/csv.txt");
  REQUIRE(feed_until_done(pty, mon));
  CHECK(mon.status() == 0);
  const auto rows = lines_starting(mon.log(), 't');
  const std::string out = mon.log();
  CAPTURE(out);
  REQUIRE(rows.size() == 1);  // the header
  std::string header = "t_s,seq";
  for (const auto& f : serial::field_names(static_cast<uint8_t>(msg::MsgId::NavState)))
    header += "," + f;
  CHECK(rows[0] == header);
  const auto data = lines_starting(out, '0');
  REQUIRE(data.size() == 2);
  for (const auto& r : data)
    CHECK(std::count(r.begin(), r.end(), ',') == std::count(header.begin(), header.end(), ','));
  std::string err;
  CHECK(test::run_command({TANDEM_CLI_BIN, "monitor", "--serial", pty.path, "--message", "Nope"},
                          &err) == 2);
  CHECK(err.find("--message 'Nope' is not a message (") != std::string::npos);
  CHECK(test::run_command({TANDEM_CLI_BIN, "monitor", "--serial", pty.path, "--json", "--csv"},
                          &err) == 2);
}

TEST_CASE("send, monitor and param name the port the same way", "[serial-tools]") {
  for (const char* opt : {"--serial", "--port", "-P"}) {
    std::string out;
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{TANDEM_CLI_BIN, "send", opt, "/nonexistent/ttyX", "hover"},
          std::vector<std::string>{TANDEM_CLI_BIN, "monitor", opt, "/nonexistent/ttyX"},
          std::vector<std::string>{TANDEM_CLI_BIN, "param", "list", opt, "/nonexistent/ttyX"}}) {
      CAPTURE(args[1], opt);
      CHECK(test::run_command(args, &out) == 1);
      CHECK(out.find("cannot open /nonexistent/ttyX: No such file or directory") !=
            std::string::npos);
    }
  }
}

TEST_CASE("tandem send and monitor on a socat pty pair, as the docs show", "[serial-tools]") {
  if (::access("/usr/bin/socat", X_OK) != 0) {
    WARN("socat not installed (scripts/bootstrap installs it): skipped");
    return;
  }
  test::TempDir tmp("socat");
  const std::string a = tmp.path + "/ttyA", b = tmp.path + "/ttyB";
  test::Process socat({"/usr/bin/socat", "pty,raw,echo=0,link=" + a, "pty,raw,echo=0,link=" + b},
                      tmp.path + "/socat.log");
  REQUIRE(test::wait_until(
      [&] { return ::access(a.c_str(), F_OK) == 0 && ::access(b.c_str(), F_OK) == 0; }, 10));
  test::Process mon({TANDEM_CLI_BIN, "monitor", "--serial", b, "--count", "3", "--duration", "20",
                     "--stats-every", "0"},
                    tmp.path + "/mon.txt");
  REQUIRE(!mon.wait_for_line("stale bytes discarded", 10).empty());
  std::string out;
  CHECK(test::run_command(
            {TANDEM_CLI_BIN, "send", "--serial", a, "land", "--duration", "1", "--rate", "10"},
            &out) == 0);
  CAPTURE(out, mon.log());
  CHECK(mon.wait_exit(10));
  CHECK(mon.status() == 0);
  CHECK(count_of(mon.log(), " Command mode=Land") == 3);
}
