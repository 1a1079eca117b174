// The one serial-port layer of the Linux programs: POSIX termios, raw 8N1, no flow
// control, non-blocking. The drone-proxy (static armel, 2.6 kernels) and the follower
// (static armhf) use open_serial() on their own poll loops; the host tools use
// SerialPort, which adds blocking reads/writes with timeouts. It works the same on
// UARTs, USB-serial adapters and ptys (socat pairs, tests): termios needs no modem lines.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <stdexcept>
#include <string>

namespace tandem::posix {

// The baud rates open_serial() sets (Linux termios has a constant for each).
#define TANDEM_SERIAL_BAUDS(X) \
  X(9600) X(19200) X(38400) X(57600) X(115200) X(230400) X(460800) X(921600)

bool supported_baud(uint32_t baud);
// "9600, 19200, ..., 921600", for error messages and --help.
const char* supported_bauds_text();
// "unsupported baud rate 1234 (use 115200; possible: 9600, ...)".
std::string unsupported_baud_message(uint32_t baud);

// Opens `path` non-blocking, raw 8N1 at `baud`, without flow control, and discards
// what was waiting in the input queue (*stale_bytes: how much). Returns the fd, or -1
// with *error set to one line naming the port: "cannot open /dev/ttyO3: No such file
// or directory", "/dev/null is not a serial port (...)", "unsupported baud rate ...".
int open_serial(const std::string& path, uint32_t baud, std::string* error,
                size_t* stale_bytes = nullptr);

struct SerialError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A serial port for the host tools: owns the fd; throws SerialError naming the port.
class SerialPort {
 public:
  SerialPort(const std::string& path, uint32_t baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Writes everything within `timeout_ms` in total; throws on error or timeout.
  void write_all(const uint8_t* data, size_t n, int timeout_ms = 1000);
  // What arrives within `timeout_ms` (returns as soon as any byte did); 0 on timeout.
  size_t read_some(uint8_t* buf, size_t cap, int timeout_ms);
  // Waits until everything written has left the port.
  void drain();
  // Bytes already queued when the port was opened (flushed then; stale frames).
  size_t stale_bytes() const { return stale_bytes_; }
  const std::string& path() const { return path_; }
  int fd() const { return fd_; }

 private:
  std::string path_;
  int fd_ = -1;
  size_t stale_bytes_ = 0;
};

}  // namespace tandem::posix
