// A byte link to the leader: the interface ParamClient talks through, and its serial
// implementation on the one serial layer (tandem/posix/serial_port.hpp: termios raw
// 8N1; USB-serial adapters and ptys alike).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "tandem/posix/serial_port.hpp"

namespace tandem::leader_tools {

class ByteLink {
 public:
  virtual ~ByteLink() = default;
  virtual void write(const uint8_t* data, size_t size) = 0;
  // Up to `cap` bytes that arrive within `timeout_ms` (returns as soon as any arrived);
  // 0 on timeout.
  virtual size_t read(uint8_t* buf, size_t cap, int timeout_ms) = 0;
};

class SerialLink final : public ByteLink {
 public:
  // Throws posix::SerialError naming the port when it cannot be opened, is no serial
  // device or the baud rate is not a standard one.
  SerialLink(const std::string& path, unsigned baud) : port_(path, baud) {}

  void write(const uint8_t* data, size_t size) override {
    port_.write_all(data, size);
    port_.drain();
  }
  size_t read(uint8_t* buf, size_t cap, int timeout_ms) override {
    return port_.read_some(buf, cap, timeout_ms);
  }

 private:
  posix::SerialPort port_;
};

}  // namespace tandem::leader_tools
