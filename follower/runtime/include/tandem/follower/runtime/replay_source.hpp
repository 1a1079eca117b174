// replay:DIR[@RATE]: the frame files of a directory in name order, at RATE frames per
// second on the monotonic clock (capture time = the frame's slot), or as fast as the
// program takes them when no rate is given (capture time = when it was read).
#pragma once

#include <string>
#include <vector>

#include "tandem/follower/runtime/frame_files.hpp"
#include "tandem/follower/runtime/frame_source.hpp"

namespace tandem::follower::runtime {

class ReplaySource final : public FrameSource {
 public:
  // Lists DIR and reads its first frame to check it; throws CameraError. rate_hz 0: as
  // fast as possible. The schedule starts at `start_us`.
  ReplaySource(const std::string& dir, double rate_hz, const CameraRequest& request,
               uint64_t start_us);
  ReadStatus read(uint64_t now_us, CameraFrame* out) override;
  uint64_t next_due_us() const override;
  std::string describe() const override;
  size_t frame_count() const { return files_.size(); }

 private:
  std::string dir_;
  double rate_hz_;
  int width_, height_;
  uint64_t start_us_;
  std::vector<std::string> files_;
  size_t next_ = 0;
  FrameFile frame_;
};

}  // namespace tandem::follower::runtime
