// The follower's end of the serial link to its drone-proxy: a raw 8N1 termios port
// (115200 baud on the AR.Drone 2.0's /dev/ttyO3; ptys in tests) carrying the protocol
// of common/link.hpp. Non-blocking: reads what is there, writes what the port takes.
#pragma once

#include <stdint.h>

#include <string>

#include "tandem/link.hpp"
#include "tandem/posix/serial_port.hpp"

namespace tandem::follower::runtime {

// The port is opened by the one termios layer (tandem/posix/serial_port.hpp): fd or -1
// with *error ("cannot open /dev/ttyO3: No such file or directory", "... is not a
// serial port"); supported_baud() is its baud table.
inline int open_serial_port(const std::string& path, uint32_t baud, std::string* error) {
  return posix::open_serial(path, baud, error);
}
inline bool supported_baud(uint32_t baud) {
  return posix::supported_baud(baud);
}

class SerialLink {
 public:
  SerialLink(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  ~SerialLink();
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  int fd() const { return fd_; }
  bool lost() const { return fd_ < 0; }
  const std::string& error() const { return error_; }

  // Reads every pending byte; calls on_nav(const msg::NavState&) and
  // on_heartbeat(const msg::Heartbeat&) for each valid frame. A hang-up or read error
  // closes the port (lost() then holds, with error()).
  template <typename OnNav, typename OnHeartbeat>
  void read_available(OnNav&& on_nav, OnHeartbeat&& on_heartbeat);
  // Writes one Command frame; false (and counted) if the port did not take all of it.
  bool send(const msg::Command& command);
  uint32_t write_failures() const { return write_failures_; }
  const Receiver& receiver() const { return rx_; }
  // Called when poll() reports POLLHUP/POLLERR/POLLNVAL on fd().
  void hung_up();

 private:
  long read_some(uint8_t* buf, unsigned long cap);  // > 0 bytes, 0 nothing now, < 0 closed (lost)
  void close_with(const std::string& why);
  int fd_;
  std::string path_, error_;
  Receiver rx_;
  Sender tx_;
  uint32_t write_failures_ = 0;
};

template <typename OnNav, typename OnHeartbeat>
void SerialLink::read_available(OnNav&& on_nav, OnHeartbeat&& on_heartbeat) {
  uint8_t buf[512];
  while (fd_ >= 0) {
    const long n = read_some(buf, sizeof buf);
    if (n <= 0) return;
    for (long i = 0; i < n; ++i) {
      if (!rx_.push(buf[i])) continue;
      if (rx_.id() == static_cast<uint8_t>(msg::MsgId::NavState)) {
        msg::NavState s;
        if (rx_.decode(s)) on_nav(s);
      } else if (rx_.id() == static_cast<uint8_t>(msg::MsgId::Heartbeat)) {
        msg::Heartbeat h;
        if (rx_.decode(h)) on_heartbeat(h);
      }
    }
  }
}

}  // namespace tandem::follower::runtime
