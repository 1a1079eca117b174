// A serial port through libserialport, for the bench tools (`tandem send`, `tandem
// monitor`) and a USB-serial adapter on the drone's debug port.
//
// libserialport 0.1.1 and ptys (toolchain.md §6): (1) sp_get_port_by_name() rejects
// /dev/pts/N because it looks the name up under /sys/class/tty; open() retries with
// "/dev/../../../.." + the absolute path, which names the same file from both places.
// (2) sp_open() fails with "TIOCMGET ioctl failed" because ptys have no modem lines;
// there is no workaround inside the library, so tests preload a shim that fakes the
// TIOCM* ioctls on ENOTTY (tests/serial-tools/pty_ioctl_shim.c). Real adapters need
// neither. libserialport resolves the name with readlink() under /sys/class/tty, so the
// last component must be a symlink: a plain /dev/pts/N gets a temporary one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

struct sp_port;

namespace tandem::serial {

class SerialPort {
 public:
  // Opens `path` read/write, raw 8N1 at `baud`, no flow control. Throws
  // std::runtime_error with a message naming the device on failure.
  SerialPort(const std::string& path, int baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Writes everything, waiting at most `timeout_ms` in total; throws on error/timeout.
  void write_all(const uint8_t* data, size_t n, unsigned timeout_ms = 1000);
  // Reads what arrives within `timeout_ms` (at least one byte unless it times out).
  size_t read_some(uint8_t* buf, size_t cap, unsigned timeout_ms);
  void drain();
  const std::string& path() const { return path_; }

 private:
  void cleanup_link();
  std::string path_;
  std::string temp_link_, temp_dir_;  // for a pty given without a symlink
  sp_port* port_ = nullptr;
};

// The name libserialport accepts for `link`, a symlink to a pty (workaround 1 above).
std::string libserialport_name(const std::string& link);

}  // namespace tandem::serial
