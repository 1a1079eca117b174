// tandem send / tandem monitor on a pty pair (libserialport), with the two pty caveats
// of libserialport 0.1.1 (toolchain.md section 6) pinned down:
// 1. the device name must resolve through /sys/class/tty: SerialPort goes through a
//    symlink ("/dev/../../../.." + link), which these tests exercise with a plain
//    /dev/pts/N and with a symlink to it;
// 2. sp_open() needs modem-control ioctls that ptys lack: without help it fails (tested,
//    with the message the user sees); the tests preload pty_ioctl_shim.so to get past it.
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <poll.h>
#include <catch2/catch.hpp>

#include "../support/process.hpp"
#include "tandem/link.hpp"
#include "tandem/serial/message_text.hpp"

using namespace tandem;

namespace {
const std::string kShim = std::string("LD_PRELOAD=") + TANDEM_PTY_SHIM;

struct Pty {
  int master = -1, slave = -1;
  std::string path;
  Pty() {
    char name[128];
    termios t{};
    cfmakeraw(&t);
    REQUIRE(::openpty(&master, &slave, name, &t, nullptr) == 0);
    path = name;
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  }
  ~Pty() {
    ::close(master);
    ::close(slave);
  }
};
}  // namespace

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

TEST_CASE("without the ioctl shim libserialport cannot open a pty: clear error", "[serial-tools]") {
  Pty pty;
  std::string out;
  const int rc = test::run_command(
      {TANDEM_CLI_BIN, "send", "--serial", pty.path, "hover", "--duration", "0"}, &out);
  CHECK(rc == 1);
  CHECK(out.find("tandem send: " + pty.path + ": cannot open") != std::string::npos);
  CHECK(out.find("libserialport cannot open ptys") != std::string::npos);
  CHECK(test::run_command({TANDEM_CLI_BIN, "send", "--serial", "/nonexistent/tty", "hover"},
                          &out) == 1);
  CHECK(out.find("/nonexistent/tty: no such serial port") != std::string::npos);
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
                                   &out, 30, {kShim});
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
                    dir + "/out.txt", {kShim});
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
