// A pty pair for tests of serial-port code: raw from the start (no line discipline
// between the two ends), the master non-blocking, neither end inherited by child
// processes (closing the master must hang the line up). Included by path, as
// process.hpp is.
#pragma once

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <string>

namespace tandem::test {

struct PtyPair {
  int master = -1, slave = -1;
  std::string path;  // the slave's name, /dev/pts/N
  PtyPair() {
    char name[128];
    termios t{};
    ::cfmakeraw(&t);
    REQUIRE(::openpty(&master, &slave, name, &t, nullptr) == 0);
    path = name;
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
    ::fcntl(slave, F_SETFD, FD_CLOEXEC);
  }
  ~PtyPair() {
    ::close(master);
    ::close(slave);
  }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;
};

}  // namespace tandem::test
