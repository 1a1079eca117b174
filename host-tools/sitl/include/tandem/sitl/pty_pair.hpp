// A raw pty for one end of a serial line: the program under test opens the slave path;
// the supervisor keeps the master (non-blocking) and the slave open (so a program that
// closes the line and reopens it finds it again). Both close-on-exec.
#pragma once

#include <string>

namespace tandem::sitl {

struct Pty {
  Pty();
  ~Pty();
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  int master = -1, slave = -1;
  std::string path;
};

}  // namespace tandem::sitl
