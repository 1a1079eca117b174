#include "tandem/follower/runtime/serial_link.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tandem::follower::runtime {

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
