// A byte link to the leader: the interface ParamClient talks through, and a serial-port
// implementation (plain termios, raw 8N1; works on USB-serial adapters and on ptys).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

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
  // Opens `path` raw 8N1 at `baud` (a standard rate); throws std::runtime_error with a
  // clear message when the port does not exist, cannot be opened or is no serial device.
  SerialLink(const std::string& path, unsigned baud);
  ~SerialLink() override;
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  void write(const uint8_t* data, size_t size) override;
  size_t read(uint8_t* buf, size_t cap, int timeout_ms) override;

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace tandem::leader_tools
