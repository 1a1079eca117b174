#include "tandem/posix/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace tandem::posix {

namespace {
bool speed_of(uint32_t baud, speed_t* s) {
  switch (baud) {
#define TANDEM_X_BAUD(b) \
  case b:                \
    *s = B##b;           \
    return true;
    TANDEM_SERIAL_BAUDS(TANDEM_X_BAUD)
#undef TANDEM_X_BAUD
  }
  return false;
}

std::string errno_text(int e) {
  std::string s = std::strerror(e);
  if (e == EACCES) s += " (permissions: join the dialout group, or use sudo)";
  if (e == EBUSY) s += " (in use by another program?)";
  return s;
}

// Raw 8N1, no flow control, reads return at once (VMIN = VTIME = 0).
bool configure(int fd, speed_t speed) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) return false;
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  return ::tcsetattr(fd, TCSANOW, &t) == 0;
}
}  // namespace

bool supported_baud(uint32_t baud) {
  speed_t s;
  return speed_of(baud, &s);
}

const char* supported_bauds_text() {
#define TANDEM_X_BAUD_TEXT(b) ", " #b
  static const char* const text = &(TANDEM_SERIAL_BAUDS(TANDEM_X_BAUD_TEXT))[2];
#undef TANDEM_X_BAUD_TEXT
  return text;
}

std::string unsupported_baud_message(uint32_t baud) {
  return "unsupported baud rate " + std::to_string(baud) +
         " (use 115200; possible: " + supported_bauds_text() + ")";
}

int open_serial(const std::string& path, uint32_t baud, std::string* error, size_t* stale_bytes) {
  speed_t speed;
  if (!speed_of(baud, &speed)) {
    *error = unsupported_baud_message(baud);
    return -1;
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = "cannot open " + path + ": " + errno_text(errno);
    return -1;
  }
  termios probe{};
  if (::tcgetattr(fd, &probe) != 0) {
    *error = path + " is not a serial port (" + std::strerror(errno) + ")";
    ::close(fd);
    return -1;
  }
  if (!configure(fd, speed)) {
    *error = "cannot configure " + path + ": " + std::strerror(errno);
    ::close(fd);
    return -1;
  }
  int queued = 0;
  if (stale_bytes) *stale_bytes = ::ioctl(fd, FIONREAD, &queued) == 0 && queued > 0 ? queued : 0;
  ::tcflush(fd, TCIOFLUSH);
  return fd;
}

SerialPort::SerialPort(const std::string& path, uint32_t baud) : path_(path) {
  std::string error;
  fd_ = open_serial(path, baud, &error, &stale_bytes_);
  if (fd_ < 0) throw SerialError(error);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write_all(const uint8_t* data, size_t n, int timeout_ms) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::milliseconds(timeout_ms);
  size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd_, data + done, n - done);
    if (w > 0) {
      done += static_cast<size_t>(w);
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR)
      throw SerialError(path_ + ": write failed: " + std::strerror(errno));
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    if (left <= 0) throw SerialError(path_ + ": write timed out (is the other end reading?)");
    pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, static_cast<int>(left));
  }
}

size_t SerialPort::read_some(uint8_t* buf, size_t cap, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0 && errno != EINTR) throw SerialError(path_ + ": read failed: " + std::strerror(errno));
  if (r <= 0) return 0;
  const ssize_t n = ::read(fd_, buf, cap);
  if (n > 0) return static_cast<size_t>(n);
  if (n < 0 && errno != EAGAIN && errno != EINTR)
    throw SerialError(path_ + ": read failed: " + std::strerror(errno));
  // poll() said readable but nothing came: the other end hung up (a pty's master
  // closed). Wait out the timeout instead of spinning.
  if (p.revents & POLLHUP) ::poll(nullptr, 0, timeout_ms);
  return 0;
}

void SerialPort::drain() {
  ::tcdrain(fd_);
}

}  // namespace tandem::posix
