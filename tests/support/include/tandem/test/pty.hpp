// Test support: a raw pseudo-terminal pair standing in for a serial port, for the
// real-process tests (a program opens `path`; the test reads and writes `master`).
#pragma once

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace tandem::test {

struct Pty {
  int master = -1, slave = -1;  // a test may close the master early (hang-up) and set -1
  std::string path;             // the slave's device, for the program under test
  Pty() {
    char name[128];
    termios t{};
    cfmakeraw(&t);
    if (::openpty(&master, &slave, name, &t, nullptr) != 0)
      throw std::runtime_error("openpty failed");
    path = name;
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    // Children must not inherit the ends: closing the master must hang the line up.
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
    ::fcntl(slave, F_SETFD, FD_CLOEXEC);
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  ~Pty() {
    if (master >= 0) ::close(master);
    ::close(slave);
  }
};

}  // namespace tandem::test
