#include "tandem/sim/sim_frame_writer.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "tandem/follower/runtime/sim_frame_wire.hpp"

namespace tandem::sim {

SimFrameWriter::SimFrameWriter(const std::string& path, double timeout_s) {
  sockaddr_un addr{};
  if (path.size() >= sizeof addr.sun_path)
    throw std::runtime_error(path + ": socket path too long");
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) return;
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    if (std::chrono::steady_clock::now() > end)
      throw std::runtime_error("cannot connect to the follower's camera socket " + path + " (" +
                               why + "); is the follower running with --camera sim:" + path + "?");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // the follower is starting
  }
}

SimFrameWriter::~SimFrameWriter() {
  if (fd_ >= 0) ::close(fd_);
}

bool SimFrameWriter::write_all(const uint8_t* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd_, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= size_t(w);
  }
  return true;
}

bool SimFrameWriter::write(const vision::ImageView& frame, uint64_t capture_us) {
  using namespace follower::runtime;
  const int row = frame.width * vision::bytes_per_pixel(frame.format);
  SimFrameHeader h;
  h.format = frame.format;
  h.width = uint16_t(frame.width);
  h.height = uint16_t(frame.height);
  h.payload_bytes = uint32_t(row * frame.height);
  h.capture_us = capture_us;
  h.sequence = sequence_;
  uint8_t head[kSimFrameHeaderBytes];
  encode_sim_frame_header(h, head);
  if (!write_all(head, sizeof head)) return false;
  for (int y = 0; y < frame.height; ++y)
    if (!write_all(frame.data + size_t(y) * size_t(frame.stride), size_t(row))) return false;
  ++sequence_;
  return true;
}

}  // namespace tandem::sim
