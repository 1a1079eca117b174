#include "tandem/follower/runtime/replay_source.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace tandem::follower::runtime {

ReplaySource::ReplaySource(const std::string& dir, double rate_hz, const CameraRequest& request,
                           uint64_t start_us)
    : dir_(dir),
      rate_hz_(rate_hz),
      width_(request.width),
      height_(request.height),
      start_us_(start_us) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw CameraError("camera replay:" + dir + ": not a directory; give a directory of .pgm, " +
                      ".png or .yuyv frames");
  }
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (is_frame_file_name(e.path().string())) files_.push_back(e.path().string());
  std::sort(files_.begin(), files_.end());
  if (files_.empty()) {
    throw CameraError("camera replay:" + dir + ": no .pgm, .png or .yuyv frames in it");
  }
  read_frame_file(files_.front(), width_, height_, &frame_);  // fails early on a bad set
}

uint64_t ReplaySource::next_due_us() const {
  if (next_ >= files_.size()) return UINT64_MAX;
  if (rate_hz_ <= 0) return 0;
  return start_us_ + uint64_t(std::llround(double(next_) * 1e6 / rate_hz_));
}

ReadStatus ReplaySource::read(uint64_t now_us, CameraFrame* out) {
  if (!error_.empty()) return ReadStatus::Lost;
  if (next_ >= files_.size()) return ReadStatus::Finished;
  const uint64_t due = next_due_us();
  if (now_us < due) return ReadStatus::NotYet;
  try {
    read_frame_file(files_[next_], width_, height_, &frame_);
  } catch (const CameraError& e) {
    error_ = e.what();
    return ReadStatus::Lost;
  }
  out->view = {frame_.bytes.data(), frame_.width, frame_.height,
               frame_.width * vision::bytes_per_pixel(frame_.format), frame_.format};
  out->capture_us = rate_hz_ > 0 ? due : now_us;
  out->sequence = uint32_t(next_);
  ++next_;
  return ReadStatus::Frame;
}

std::string ReplaySource::describe() const {
  return "replay " + dir_ + ": " + std::to_string(files_.size()) + " frames, " +
         std::string(vision::to_string(frame_.format)) + " " + std::to_string(width_) + "x" +
         std::to_string(height_) + ", " +
         (rate_hz_ > 0 ? std::to_string(rate_hz_) + " fps" : std::string("as fast as possible"));
}

}  // namespace tandem::follower::runtime
