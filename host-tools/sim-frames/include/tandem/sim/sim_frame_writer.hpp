// The renderer's end of the follower's sim:PATH camera: connects to the follower's
// Unix-domain socket and writes frames in the wire format of
// follower/runtime/sim_frame_wire.hpp. For the closed-loop simulation and SITL.
#pragma once

#include <stdint.h>

#include <string>

#include "tandem/vision/pixel_format.hpp"

namespace tandem::sim {

class SimFrameWriter {
 public:
  // Connects to `path`, retrying every 10 ms for up to `timeout_s` (the follower may
  // still be starting). Throws std::runtime_error naming the path.
  explicit SimFrameWriter(const std::string& path, double timeout_s = 5.0);
  ~SimFrameWriter();
  SimFrameWriter(const SimFrameWriter&) = delete;
  SimFrameWriter& operator=(const SimFrameWriter&) = delete;

  // Writes one frame (blocking). capture_us: CLOCK_MONOTONIC µs, 0 = stamp on arrival.
  // False once the follower has closed the socket.
  bool write(const vision::ImageView& frame, uint64_t capture_us);
  uint32_t frames_written() const { return sequence_; }

 private:
  bool write_all(const uint8_t* p, size_t n);
  int fd_ = -1;
  uint32_t sequence_ = 0;
};

}  // namespace tandem::sim
