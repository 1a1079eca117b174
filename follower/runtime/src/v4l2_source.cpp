// V4L2 capture: negotiation (QUERYCAP, ENUM_FMT, S_FMT, S_PARM), mmap buffers (REQBUFS,
// QUERYBUF, mmap, QBUF), streaming (STREAMON, DQBUF/QBUF). Every call goes through the
// V4l2Io seam so that a fake device can test it.
#include "tandem/follower/runtime/v4l2_source.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/mman.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace tandem::follower::runtime {

namespace {

using vision::PixelFormat;

constexpr PixelFormat kPreference[] = {PixelFormat::BayerBggr, PixelFormat::BayerGrbg,
                                       PixelFormat::BayerRggb, PixelFormat::BayerGbrg,
                                       PixelFormat::Yuyv};

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

uint32_t v4l2_fourcc_of(PixelFormat f) {
  switch (f) {
    case PixelFormat::BayerBggr:
      return V4L2_PIX_FMT_SBGGR8;
    case PixelFormat::BayerGrbg:
      return V4L2_PIX_FMT_SGRBG8;
    case PixelFormat::BayerRggb:
      return V4L2_PIX_FMT_SRGGB8;
    case PixelFormat::BayerGbrg:
      return V4L2_PIX_FMT_SGBRG8;
    case PixelFormat::Yuyv:
      return V4L2_PIX_FMT_YUYV;
  }
  return 0;
}

std::optional<PixelFormat> pixel_format_of_fourcc(uint32_t fourcc) {
  for (PixelFormat f : kPreference)
    if (v4l2_fourcc_of(f) == fourcc) return f;
  return std::nullopt;
}

std::string fourcc_name(uint32_t fourcc) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((fourcc >> (8 * i)) & 0xFF);
    s += (c >= 32 && c < 127) ? c : '?';
  }
  return s;
}

V4l2Source::V4l2Source(V4l2Io& io, const V4l2Options& options, const CameraRequest& request)
    : io_(io), options_(options) {
  fd_ = io_.open(options_.device.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    throw CameraError("camera " + options_.device + ": cannot open (" + std::strerror(e) + ")" +
                      (e == ENOENT   ? "; is the camera plugged in? (ls /dev/video*)"
                       : e == EACCES ? "; add the user to the 'video' group"
                                     : ""));
  }
  try {
    v4l2_capability cap{};
    if (xioctl(VIDIOC_QUERYCAP, &cap) != 0)
      fail("not a V4L2 device (VIDIOC_QUERYCAP: " + errno_text() + ")");
    const uint32_t caps =
        (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
    if (!(caps & V4L2_CAP_VIDEO_CAPTURE)) fail("is not a video capture device");
    if (!(caps & V4L2_CAP_STREAMING)) fail("does not support mmap streaming");
    negotiate_format(request);
    negotiate_rate(request);
    map_buffers(options_.buffers);
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(VIDIOC_STREAMON, &type) != 0) fail("VIDIOC_STREAMON failed: " + errno_text());
    streaming_ = true;
  } catch (...) {
    for (const Buffer& b : buffers_)
      io_.munmap(b.start, b.length);
    io_.close(fd_);
    throw;
  }
}

V4l2Source::~V4l2Source() {
  if (streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(VIDIOC_STREAMOFF, &type);
  }
  for (const Buffer& b : buffers_)
    io_.munmap(b.start, b.length);
  if (fd_ >= 0) io_.close(fd_);
}

int V4l2Source::xioctl(unsigned long request, void* arg) {
  return io_.ioctl(fd_, request, arg);
}

void V4l2Source::fail(const std::string& what) {
  throw CameraError("camera " + options_.device + ": " + what);
}

void V4l2Source::negotiate_format(const CameraRequest& request) {
  std::string offered;
  bool usable[5] = {};
  for (uint32_t i = 0;; ++i) {
    v4l2_fmtdesc d{};
    d.index = i;
    d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(VIDIOC_ENUM_FMT, &d) != 0) break;  // EINVAL ends the list
    offered += (offered.empty() ? "" : ", ") + fourcc_name(d.pixelformat);
    if (auto f = pixel_format_of_fourcc(d.pixelformat)) usable[static_cast<int>(*f)] = true;
  }
  std::optional<PixelFormat> chosen;
  if (options_.format) {
    if (!usable[static_cast<int>(*options_.format)]) {
      fail("does not offer " + fourcc_name(v4l2_fourcc_of(*options_.format)) + " (it offers: " +
           (offered.empty() ? "nothing" : offered) + "); drop ?format= or pick one of those");
    }
    chosen = options_.format;
  } else {
    for (PixelFormat f : kPreference)
      if (!chosen && usable[static_cast<int>(f)]) chosen = f;
  }
  if (!chosen) {
    fail("offers no raw 8-bit Bayer or YUYV format (it offers: " +
         (offered.empty() ? "nothing" : offered) + "); use a raw Bayer or YUYV camera");
  }
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = static_cast<uint32_t>(request.width);
  fmt.fmt.pix.height = static_cast<uint32_t>(request.height);
  fmt.fmt.pix.pixelformat = v4l2_fourcc_of(*chosen);
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  if (xioctl(VIDIOC_S_FMT, &fmt) != 0) fail("VIDIOC_S_FMT failed: " + errno_text());
  // The driver adjusts what it cannot do instead of failing: check what it chose.
  const auto& p = fmt.fmt.pix;
  const std::string want = std::to_string(request.width) + "x" + std::to_string(request.height);
  if (p.pixelformat != v4l2_fourcc_of(*chosen)) {
    fail("switched " + fourcc_name(v4l2_fourcc_of(*chosen)) + " to " + fourcc_name(p.pixelformat) +
         " at " + want + "; pick another ?format=");
  }
  if (int(p.width) != request.width || int(p.height) != request.height) {
    fail("cannot do " + want + " in " + fourcc_name(p.pixelformat) + " (nearest: " +
         std::to_string(p.width) + "x" + std::to_string(p.height) + "); use a camera that can");
  }
  format_ = *chosen;
  width_ = request.width;
  height_ = request.height;
  const uint32_t min_stride = uint32_t(width_ * vision::bytes_per_pixel(format_));
  stride_ = int(p.bytesperline >= min_stride ? p.bytesperline : min_stride);
}

void V4l2Source::negotiate_rate(const CameraRequest& request) {
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(VIDIOC_G_PARM, &parm) != 0 ||
      !(parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME)) {
    fail("cannot set a frame rate (no V4L2_CAP_TIMEPERFRAME); " +
         std::to_string(int(request.rate_hz)) + " fps cannot be guaranteed");
  }
  parm.parm.capture.timeperframe.numerator = 1000;
  parm.parm.capture.timeperframe.denominator = uint32_t(std::lround(request.rate_hz * 1000));
  if (xioctl(VIDIOC_S_PARM, &parm) != 0) fail("VIDIOC_S_PARM failed: " + errno_text());
  const auto& tpf = parm.parm.capture.timeperframe;
  rate_hz_ = tpf.numerator ? double(tpf.denominator) / tpf.numerator : 0;
  // 1 % tolerance: drivers report e.g. 1/60 or 1001/60000.
  if (std::abs(rate_hz_ - request.rate_hz) > 0.01 * request.rate_hz) {
    char got[32];
    std::snprintf(got, sizeof got, "%.2f", rate_hz_);
    fail("cannot do " + std::to_string(int(request.rate_hz)) + " fps at " + std::to_string(width_) +
         "x" + std::to_string(height_) + " " + fourcc_name(v4l2_fourcc_of(format_)) +
         " (driver set " + got +
         " fps); ask for that rate with v4l2:DEV@RATE or use a faster camera");
  }
}

void V4l2Source::map_buffers(int count) {
  v4l2_requestbuffers req{};
  req.count = uint32_t(count);
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (xioctl(VIDIOC_REQBUFS, &req) != 0) fail("VIDIOC_REQBUFS (mmap) failed: " + errno_text());
  if (req.count < 2) fail("gave " + std::to_string(req.count) + " buffer(s); 2 or more needed");
  const size_t need = size_t(stride_) * size_t(height_);
  for (uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = i;
    if (xioctl(VIDIOC_QUERYBUF, &b) != 0) fail("VIDIOC_QUERYBUF failed: " + errno_text());
    if (b.length < need) fail("buffer of " + std::to_string(b.length) + " bytes < one frame");
    void* p = io_.mmap(b.length, fd_, off_t(b.m.offset));
    if (p == MAP_FAILED) fail("mmap of buffer " + std::to_string(i) + " failed: " + errno_text());
    buffers_.push_back({p, b.length});
    if (xioctl(VIDIOC_QBUF, &b) != 0) fail("VIDIOC_QBUF failed: " + errno_text());
  }
}

void V4l2Source::requeue_held() {
  if (held_ < 0) return;
  v4l2_buffer b{};
  b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  b.memory = V4L2_MEMORY_MMAP;
  b.index = uint32_t(held_);
  held_ = -1;
  if (xioctl(VIDIOC_QBUF, &b) != 0 && errno != ENODEV) ++skipped_;
}

ReadStatus V4l2Source::read(uint64_t now_us, CameraFrame* out) {
  if (!error_.empty()) return ReadStatus::Lost;
  requeue_held();
  const size_t need = size_t(stride_) * size_t(height_);
  for (;;) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    if (xioctl(VIDIOC_DQBUF, &b) != 0) {
      if (errno == EAGAIN) return ReadStatus::NotYet;
      error_ = "camera " + options_.device + ": capture failed (" + errno_text() + ")";
      return ReadStatus::Lost;
    }
    if (b.index >= buffers_.size()) {
      error_ = "camera " + options_.device + ": driver returned buffer " + std::to_string(b.index) +
               " of " + std::to_string(buffers_.size());
      return ReadStatus::Lost;
    }
    if ((b.flags & V4L2_BUF_FLAG_ERROR) || b.bytesused < need) {
      // A corrupted or short frame: give the buffer back and look for the next one.
      ++skipped_;
      held_ = int(b.index);
      requeue_held();
      continue;
    }
    held_ = int(b.index);
    const bool mono = (b.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
    const uint64_t stamp = uint64_t(b.timestamp.tv_sec) * 1000000u + uint64_t(b.timestamp.tv_usec);
    out->view = {static_cast<const uint8_t*>(buffers_[b.index].start), width_, height_, stride_,
                 format_};
    out->capture_us = mono && stamp != 0 ? stamp : now_us;
    out->sequence = b.sequence;
    return ReadStatus::Frame;
  }
}

std::string V4l2Source::describe() const {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.2f", rate_hz_);
  return "v4l2 " + options_.device + " " + fourcc_name(v4l2_fourcc_of(format_)) + " " +
         std::to_string(width_) + "x" + std::to_string(height_) + " @ " + rate + " fps, " +
         std::to_string(buffers_.size()) + " mmap buffers";
}

}  // namespace tandem::follower::runtime
