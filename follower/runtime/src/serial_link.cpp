#include "tandem/follower/runtime/serial_link.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tandem::follower::runtime {

namespace {
bool speed_of(uint32_t baud, speed_t* s) {
  switch (baud) {
    case 9600:
      *s = B9600;
      return true;
    case 19200:
      *s = B19200;
      return true;
    case 38400:
      *s = B38400;
      return true;
    case 57600:
      *s = B57600;
      return true;
    case 115200:
      *s = B115200;
      return true;
    case 230400:
      *s = B230400;
      return true;
    case 460800:
      *s = B460800;
      return true;
    case 921600:
      *s = B921600;
      return true;
    default:
      return false;
  }
}
}  // namespace

bool supported_baud(uint32_t baud) {
  speed_t s;
  return speed_of(baud, &s);
}

int open_serial_port(const std::string& path, uint32_t baud, std::string* error) {
  speed_t speed;
  if (!speed_of(baud, &speed)) {
    *error = "unsupported baud rate " + std::to_string(baud) + " (use 115200)";
    return -1;
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = "cannot open " + path + ": " + std::strerror(errno);
    return -1;
  }
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    *error = path + " is not a serial port (" + std::strerror(errno) + ")";
    ::close(fd);
    return -1;
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    *error = "cannot configure " + path + ": " + std::strerror(errno);
    ::close(fd);
    return -1;
  }
  ::tcflush(fd, TCIOFLUSH);
  return fd;
}

SerialLink::~SerialLink() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialLink::close_with(const std::string& why) {
  if (fd_ < 0) return;
  error_ = "serial " + path_ + ": " + why;
  ::close(fd_);
  fd_ = -1;
}

void SerialLink::hung_up() {
  close_with("hung up (device unplugged or the other end closed)");
}

long SerialLink::read_some(uint8_t* buf, unsigned long cap) {
  const ssize_t n = ::read(fd_, buf, cap);
  if (n > 0) return long(n);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // With VMIN = VTIME = 0 an empty port reads 0 (not EAGAIN): a hang-up shows in poll()
  // (hung_up()). A vanished USB adapter reads EIO or ENODEV.
  if (n < 0) close_with(std::string("read failed (") + std::strerror(errno) + ")");
  return n == 0 ? 0 : -1;
}

bool SerialLink::send(const msg::Command& command) {
  if (fd_ < 0) return false;
  uint8_t buf[frame::kMaxEncoded];
  const uint8_t n = tx_.encode(command, buf, sizeof buf);
  const ssize_t w = n ? ::write(fd_, buf, n) : -1;
  if (w == n) return true;
  ++write_failures_;
  if (w < 0 && (errno == EIO || errno == ENODEV || errno == EBADF))
    close_with(std::string("write failed (") + std::strerror(errno) + ")");
  return false;
}

}  // namespace tandem::follower::runtime
