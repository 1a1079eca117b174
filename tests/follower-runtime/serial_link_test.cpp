// The follower's serial link on a pty pair: frames both ways, garbage ignored, and a
// port that vanishes (the master closed) reported as lost instead of crashing.
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstring>

#include "tandem/follower/runtime/serial_link.hpp"

using namespace tandem;
using namespace tandem::follower::runtime;

TEST_CASE("serial: NavState and Heartbeat in, Command out, over a pty", "[serial]") {
  int master = -1, slave = -1;
  char name[128];
  REQUIRE(::openpty(&master, &slave, name, nullptr, nullptr) == 0);
  std::string err;
  const int fd = open_serial_port(name, 115200, &err);
  REQUIRE(fd >= 0);
  SerialLink link(fd, name);

  Sender proxy_tx;
  uint8_t buf[frame::kMaxEncoded * 3 + 8];
  size_t n = 0;
  const char garbage[] = "console text\r\n";
  std::memcpy(buf, garbage, sizeof garbage - 1);
  n += sizeof garbage - 1;
  msg::NavState nav;
  nav.altitude_mm = decltype(nav.altitude_mm)::from_raw(1234);
  n += proxy_tx.encode(nav, buf + n, uint8_t(sizeof buf - n));
  msg::Heartbeat hb;
  hb.failsafe = msg::FailsafeLevel::Hover;
  n += proxy_tx.encode(hb, buf + n, uint8_t(sizeof buf - n));
  REQUIRE(::write(master, buf, n) == ssize_t(n));

  int navs = 0, hbs = 0;
  for (int i = 0; i < 100 && (navs == 0 || hbs == 0); ++i) {
    pollfd p{link.fd(), POLLIN, 0};
    ::poll(&p, 1, 20);
    link.read_available(
        [&](const msg::NavState& s) {
          CHECK(s.altitude_mm.raw() == 1234);
          ++navs;
        },
        [&](const msg::Heartbeat& h) {
          CHECK(h.failsafe == msg::FailsafeLevel::Hover);
          ++hbs;
        });
  }
  CHECK(navs == 1);
  CHECK(hbs == 1);

  msg::Command c;
  c.mode = msg::CommandMode::Move;
  c.roll = CmdFraction::from_double(0.25);
  REQUIRE(link.send(c));
  Receiver rx;
  msg::Command got;
  bool have = false;
  for (int i = 0; i < 100 && !have; ++i) {
    pollfd p{master, POLLIN, 0};
    ::poll(&p, 1, 20);
    uint8_t b[64];
    const ssize_t r = ::read(master, b, sizeof b);
    for (ssize_t k = 0; k < r; ++k)
      if (rx.push(b[k]) && rx.decode(got)) have = true;
  }
  REQUIRE(have);
  CHECK(got.mode == msg::CommandMode::Move);
  CHECK(got.roll.raw() == c.roll.raw());

  // The port vanishes: the other end closes.
  ::close(master);
  ::close(slave);
  pollfd p{link.fd(), POLLIN, 0};
  ::poll(&p, 1, 100);
  if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) link.hung_up();
  link.read_available([](const msg::NavState&) {}, [](const msg::Heartbeat&) {});
  CHECK(link.lost());
  CHECK(link.error().find("serial " + std::string(name) + ": ") == 0);
  CHECK_FALSE(link.send(c));
}

TEST_CASE("serial: unopenable ports and bad baud rates are named", "[serial]") {
  std::string err;
  CHECK(open_serial_port("/nonexistent/ttyO3", 115200, &err) == -1);
  CHECK(err == "cannot open /nonexistent/ttyO3: No such file or directory");
  CHECK(open_serial_port("/dev/null", 115200, &err) == -1);
  CHECK(err.find("/dev/null is not a serial port") == 0);
  CHECK(open_serial_port("/dev/null", 1234, &err) == -1);
  CHECK(err.rfind("unsupported baud rate 1234 (use 115200", 0) == 0);
  CHECK(supported_baud(115200));
}
