// sim:PATH: the follower listens on a Unix-domain socket at PATH and takes frames
// (sim_frame_wire.hpp) from the one renderer process that connects. Frames of another
// size than requested, or a broken stream, make the source Lost (the failsafe path).
#pragma once

#include <string>
#include <vector>

#include "tandem/follower/runtime/frame_source.hpp"
#include "tandem/follower/runtime/sim_frame_wire.hpp"

namespace tandem::follower::runtime {

class SimSource final : public FrameSource {
 public:
  // Creates the socket (replacing a stale one); throws CameraError.
  SimSource(const std::string& path, const CameraRequest& request);
  ~SimSource() override;
  SimSource(const SimSource&) = delete;
  SimSource& operator=(const SimSource&) = delete;

  ReadStatus read(uint64_t now_us, CameraFrame* out) override;
  int poll_fd() const override { return conn_ >= 0 ? conn_ : listen_; }
  std::string describe() const override;
  bool connected() const { return conn_ >= 0; }

 private:
  bool fill(size_t want);  // reads towards `want` buffered bytes; false on EOF/error
  ReadStatus lost(const std::string& why);

  std::string path_;
  CameraRequest request_;
  int listen_ = -1, conn_ = -1;
  bool ended_ = false;
  std::vector<uint8_t> buf_;  // header + payload of the frame being received
  size_t have_ = 0;
  std::vector<uint8_t> frame_;  // the frame lent to the caller
  SimFrameHeader header_;
};

}  // namespace tandem::follower::runtime
