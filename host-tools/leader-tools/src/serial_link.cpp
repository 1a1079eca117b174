#include "tandem/leader_tools/serial_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tandem::leader_tools {

namespace {
speed_t speed_of(unsigned baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    default:
      throw std::runtime_error("unsupported baud rate " + std::to_string(baud) +
                               " (9600, 19200, 38400, 57600, 115200, 230400)");
  }
}
}  // namespace

SerialLink::SerialLink(const std::string& path, unsigned baud) : path_(path) {
  const speed_t speed = speed_of(baud);
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw std::runtime_error("serial port " + path + " does not exist");
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd_ < 0)
    throw std::runtime_error("cannot open serial port " + path + ": " + std::strerror(errno));
  termios t;
  if (::tcgetattr(fd_, &t) != 0) {
    ::close(fd_);
    throw std::runtime_error(path + " is not a serial port");
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd_, TCSANOW, &t) != 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error("cannot configure serial port " + path + ": " + std::strerror(e));
  }
  ::tcflush(fd_, TCIOFLUSH);
}

SerialLink::~SerialLink() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialLink::write(const uint8_t* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR)
      throw std::runtime_error("writing to " + path_ + ": " + std::strerror(errno));
    pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, 100);
  }
  ::tcdrain(fd_);
}

size_t SerialLink::read(uint8_t* buf, size_t cap, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0 && errno != EINTR)
    throw std::runtime_error("reading " + path_ + ": " + std::strerror(errno));
  if (r <= 0) return 0;
  const ssize_t n = ::read(fd_, buf, cap);
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw std::runtime_error("reading " + path_ + ": " + std::strerror(errno));
  }
  return static_cast<size_t>(n);
}

}  // namespace tandem::leader_tools
