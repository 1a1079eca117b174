#include "tandem/follower/runtime/sim_source.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tandem::follower::runtime {

SimSource::SimSource(const std::string& path, const CameraRequest& request)
    : path_(path), request_(request) {
  sockaddr_un addr{};
  if (path.empty() || path.size() >= sizeof addr.sun_path) {
    throw CameraError("camera sim:" + path + ": socket path empty or longer than " +
                      std::to_string(sizeof addr.sun_path - 1) + " bytes");
  }
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  listen_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  ::unlink(path.c_str());  // a stale socket of an earlier run
  if (listen_ < 0 || ::bind(listen_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listen_, 1) != 0) {
    const std::string e = std::strerror(errno);
    if (listen_ >= 0) ::close(listen_);
    throw CameraError("camera sim:" + path + ": cannot listen (" + e + ")");
  }
  const size_t frame_bytes = size_t(request.width) * size_t(request.height) * 2;
  buf_.resize(kSimFrameHeaderBytes + frame_bytes);
  frame_.resize(frame_bytes);
}

SimSource::~SimSource() {
  if (conn_ >= 0) ::close(conn_);
  if (listen_ >= 0) ::close(listen_);
  ::unlink(path_.c_str());
}

ReadStatus SimSource::lost(const std::string& why) {
  error_ = "camera sim:" + path_ + ": " + why;
  return ReadStatus::Lost;
}

bool SimSource::fill(size_t want) {
  while (have_ < want) {
    const ssize_t n = ::read(conn_, buf_.data() + have_, want - have_);
    if (n > 0) {
      have_ += size_t(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    ended_ = true;  // EOF or a socket error: the renderer is gone
    return false;
  }
  return true;
}

ReadStatus SimSource::read(uint64_t now_us, CameraFrame* out) {
  if (!error_.empty()) return ReadStatus::Lost;
  if (ended_) return ReadStatus::Finished;
  if (conn_ < 0) {
    conn_ = ::accept4(listen_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (conn_ < 0) return ReadStatus::NotYet;
  }
  if (!fill(kSimFrameHeaderBytes))
    return have_ == 0 ? ReadStatus::Finished : lost("renderer closed mid-frame");
  if (have_ < kSimFrameHeaderBytes) return ReadStatus::NotYet;
  const std::string bad = decode_sim_frame_header(buf_.data(), &header_);
  if (!bad.empty()) return lost("malformed frame header: " + bad);
  if (header_.width != request_.width || header_.height != request_.height) {
    return lost("frame of " + std::to_string(header_.width) + "x" + std::to_string(header_.height) +
                ", " + std::to_string(request_.width) + "x" + std::to_string(request_.height) +
                " expected");
  }
  const size_t total = kSimFrameHeaderBytes + header_.payload_bytes;
  if (!fill(total)) return lost("renderer closed mid-frame");
  if (have_ < total) return ReadStatus::NotYet;
  std::memcpy(frame_.data(), buf_.data() + kSimFrameHeaderBytes, header_.payload_bytes);
  have_ = 0;
  out->view = {frame_.data(), header_.width, header_.height,
               header_.width * vision::bytes_per_pixel(header_.format), header_.format};
  out->capture_us = header_.capture_us ? header_.capture_us : now_us;
  out->sequence = header_.sequence;
  return ReadStatus::Frame;
}

std::string SimSource::describe() const {
  return "sim " + path_ + ": " + std::to_string(request_.width) + "x" +
         std::to_string(request_.height) + " frames from a renderer process" +
         (conn_ >= 0 ? "" : " (waiting for it to connect)");
}

}  // namespace tandem::follower::runtime
