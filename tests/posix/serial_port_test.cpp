// The one serial layer (tandem/posix/serial_port.hpp) on ptys: the baud table, the
// one-line errors, stale input discarded and counted, reads and writes with timeouts.
#include "tandem/posix/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <string>

#include "tandem/test/pty.hpp"

using namespace tandem;

using Pty = test::Pty;

TEST_CASE("one baud table: the rates termios sets, named in the message", "[posix]") {
  for (uint32_t b : {9600u, 19200u, 38400u, 57600u, 115200u, 230400u, 460800u, 921600u})
    CHECK(posix::supported_baud(b));
  for (uint32_t b : {0u, 1234u, 115201u, 1000000u})
    CHECK_FALSE(posix::supported_baud(b));
  CHECK(std::string(posix::supported_bauds_text()) ==
        "9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600");
  CHECK(posix::unsupported_baud_message(1234) ==
        "unsupported baud rate 1234 (use 115200; possible: 9600, 19200, 38400, 57600, 115200, "
        "230400, 460800, 921600)");
}

TEST_CASE("open_serial: each failure is one line naming the port", "[posix]") {
  std::string err;
  CHECK(posix::open_serial("/nonexistent/ttyO3", 115200, &err) == -1);
  CHECK(err == "cannot open /nonexistent/ttyO3: No such file or directory");
  CHECK(posix::open_serial("/dev/null", 115200, &err) == -1);
  CHECK(err.rfind("/dev/null is not a serial port (", 0) == 0);
  Pty pty;
  CHECK(posix::open_serial(pty.path, 1234, &err) == -1);
  CHECK(err.rfind("unsupported baud rate 1234", 0) == 0);
  CHECK_THROWS_AS(posix::SerialPort("/nonexistent/ttyO3", 115200), posix::SerialError);
}

TEST_CASE("open_serial: raw 8N1, non-blocking, stale input discarded and counted", "[posix]") {
  Pty pty;
  const char stale[] = "stale\x11\x13\r\n";
  REQUIRE(::write(pty.master, stale, sizeof stale - 1) == ssize_t(sizeof stale - 1));
  // The pty moves the bytes to the slave's queue asynchronously: wait until they are there.
  pollfd p{pty.slave, POLLIN, 0};
  REQUIRE(::poll(&p, 1, 2000) == 1);
  std::string err;
  size_t discarded = 0;
  const int fd = posix::open_serial(pty.path, 115200, &err, &discarded);
  REQUIRE(fd >= 0);
  CHECK(discarded == sizeof stale - 1);
  CHECK((::fcntl(fd, F_GETFL) & O_NONBLOCK) != 0);
  termios t{};
  REQUIRE(::tcgetattr(fd, &t) == 0);
  CHECK(::cfgetospeed(&t) == B115200);
  CHECK((t.c_cflag & CSIZE) == CS8);
  CHECK((t.c_cflag & (PARENB | CSTOPB | CRTSCTS)) == 0);
  CHECK((t.c_iflag & (IXON | IXOFF | ICRNL)) == 0);
  CHECK((t.c_lflag & (ICANON | ECHO)) == 0);
  uint8_t b[16];
  CHECK(::read(fd, b, sizeof b) <= 0);  // nothing of the stale bytes is left
  ::close(fd);
}

TEST_CASE("SerialPort: bytes through unchanged, reads time out, path kept", "[posix]") {
  Pty pty;
  posix::SerialPort port(pty.path, 57600);
  CHECK(port.path() == pty.path);
  CHECK(port.stale_bytes() == 0);
  const uint8_t out[] = {0x00, 0x11, 0x13, '\r', '\n', 0xff};
  port.write_all(out, sizeof out);
  port.drain();
  uint8_t got[16];
  pollfd p{pty.master, POLLIN, 0};
  REQUIRE(::poll(&p, 1, 2000) == 1);
  REQUIRE(::read(pty.master, got, sizeof got) == ssize_t(sizeof out));
  CHECK(std::equal(out, out + sizeof out, got));
  uint8_t buf[16];
  CHECK(port.read_some(buf, sizeof buf, 20) == 0);  // nothing: the timeout
  REQUIRE(::write(pty.master, out, sizeof out) == ssize_t(sizeof out));
  size_t n = 0;
  for (int i = 0; i < 10 && n < sizeof out; ++i)
    n += port.read_some(buf + n, sizeof buf - n, 100);
  CHECK(n == sizeof out);
  CHECK(std::equal(out, out + sizeof out, buf));
}
