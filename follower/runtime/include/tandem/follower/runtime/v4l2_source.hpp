// V4L2 capture with mmap streaming: raw Bayer (SBGGR8/SGRBG8/SRGGB8/SGBRG8) or YUYV at
// the requested size and rate, or a CameraError that says what the device offers.
#pragma once

#include <stdint.h>

#include <optional>
#include <string>
#include <vector>

#include "tandem/follower/runtime/frame_source.hpp"
#include "tandem/follower/runtime/v4l2_io.hpp"

namespace tandem::follower::runtime {

struct V4l2Options {
  std::string device = "/dev/video0";
  // Only this format (else the first the device offers of Bayer, then YUYV).
  std::optional<vision::PixelFormat> format;
  int buffers = 4;  // mmap buffers requested from the driver
};

class V4l2Source final : public FrameSource {
 public:
  // Opens, negotiates, maps and starts streaming; throws CameraError. `io` must outlive
  // the source.
  V4l2Source(V4l2Io& io, const V4l2Options& options, const CameraRequest& request);
  ~V4l2Source() override;
  V4l2Source(const V4l2Source&) = delete;
  V4l2Source& operator=(const V4l2Source&) = delete;

  ReadStatus read(uint64_t now_us, CameraFrame* out) override;
  int poll_fd() const override { return fd_; }
  std::string describe() const override;

  vision::PixelFormat format() const { return format_; }
  int stride() const { return stride_; }
  double rate_hz() const { return rate_hz_; }
  size_t buffer_count() const { return buffers_.size(); }

 private:
  struct Buffer {
    void* start = nullptr;
    size_t length = 0;
  };
  void negotiate_format(const CameraRequest& request);
  void negotiate_rate(const CameraRequest& request);
  void map_buffers(int count);
  void requeue_held();
  [[noreturn]] void fail(const std::string& what);
  int xioctl(unsigned long request, void* arg);

  V4l2Io& io_;
  V4l2Options options_;
  int fd_ = -1;
  vision::PixelFormat format_ = vision::PixelFormat::BayerRggb;
  int width_ = 0, height_ = 0, stride_ = 0;
  double rate_hz_ = 0;
  std::vector<Buffer> buffers_;
  int held_ = -1;  // index of the buffer lent to the caller, requeued on the next read()
  bool streaming_ = false;
};

// The V4L2 fourcc of a pixel format, and its four-letter name ("BA81", "YUYV", ...).
uint32_t v4l2_fourcc_of(vision::PixelFormat f);
std::optional<vision::PixelFormat> pixel_format_of_fourcc(uint32_t fourcc);
std::string fourcc_name(uint32_t fourcc);

}  // namespace tandem::follower::runtime
