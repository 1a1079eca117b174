// One interface for every camera of the follower program: V4L2, IIDC (libdc1394),
// replay of a frame directory, and the simulation's socket. Each source is a thin
// wrapper that hands out frames with their capture time on the monotonic clock.
#pragma once

#include <stdint.h>

#include <stdexcept>
#include <string>

#include "tandem/vision/pixel_format.hpp"

namespace tandem::follower::runtime {

// A frame as the pipeline sees it. `view` stays valid until the source's next read().
struct CameraFrame {
  vision::ImageView view;
  uint64_t capture_us = 0;  // CLOCK_MONOTONIC, µs: when the sensor exposed it (or the best guess)
  uint32_t sequence = 0;    // the source's frame counter (gaps show dropped frames)
};

enum class ReadStatus : uint8_t {
  Frame,     // *out holds a new frame
  NotYet,    // nothing now; poll poll_fd() or wait until next_due_us()
  Finished,  // the stream ended (replay done, simulator closed): no more frames
  Lost,      // the device failed mid-run (unplugged, I/O error): see error()
};

// What the program asks every camera for; a source that cannot deliver it throws
// CameraError at construction with a message naming the device and what to do.
struct CameraRequest {
  int width = 640, height = 480;  // px
  double rate_hz = 60;            // frames per second
};

// Start-up failures: unknown URI, missing device, no usable pixel format or mode.
struct CameraError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Non-blocking. Releases the previous frame to the device, then returns the next one.
  virtual ReadStatus read(uint64_t now_us, CameraFrame* out) = 0;
  // A descriptor that becomes readable when a frame may be ready (-1: timed source).
  virtual int poll_fd() const { return -1; }
  // When a timed source has its next frame (UINT64_MAX: use poll_fd()).
  virtual uint64_t next_due_us() const { return UINT64_MAX; }
  // One line for the log: device, format, size, rate.
  virtual std::string describe() const = 0;
  // Why the source is Lost (empty otherwise).
  const std::string& error() const { return error_; }
  // Frames the source skipped (driver errors, short buffers, malformed messages).
  uint32_t skipped() const { return skipped_; }

 protected:
  std::string error_;
  uint32_t skipped_ = 0;
};

}  // namespace tandem::follower::runtime
