#include "tandem/sitl/pty_pair.hpp"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tandem::sitl {

Pty::Pty() {
  char name[128];
  termios t{};
  ::cfmakeraw(&t);
  ::cfsetspeed(&t, B115200);
  if (::openpty(&master, &slave, name, &t, nullptr) != 0)
    throw std::runtime_error(std::string("openpty: ") + std::strerror(errno));
  path = name;
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  ::fcntl(master, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave, F_SETFD, FD_CLOEXEC);
}

Pty::~Pty() {
  if (master >= 0) ::close(master);
  if (slave >= 0) ::close(slave);
}

}  // namespace tandem::sitl
