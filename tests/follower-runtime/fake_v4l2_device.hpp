// A V4L2 capture device in memory behind the V4l2Io seam, with the kernel's semantics
// for what the source uses: the driver adjusts S_FMT/S_PARM to what it can do instead
// of failing, buffers move between the driver's incoming and done queues, QBUF of a
// queued buffer and REQBUFS while streaming fail, DQBUF without a frame is EAGAIN,
// an unplugged device answers ENODEV. Frames are produced by the test (produce()).
#pragma once

#include <linux/videodev2.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "tandem/follower/runtime/v4l2_io.hpp"

namespace tandem::test {

struct FakeV4l2Device final : follower::runtime::V4l2Io {
  // Device description (what a driver would support).
  std::string path = "/dev/video7";
  uint32_t caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
  std::vector<uint32_t> formats = {V4L2_PIX_FMT_SGRBG8, V4L2_PIX_FMT_YUYV};
  std::vector<std::pair<uint32_t, uint32_t>> sizes = {{320, 240}, {640, 480}};
  std::vector<uint32_t> fps = {30, 60};  // at every size
  bool timeperframe = true;
  uint32_t max_buffers = 8;
  uint32_t row_padding = 0;  // bytes added to each line (bytesperline > width)

  // State.
  static constexpr int kFd = 42;
  bool open_ = false, streaming = false, unplugged = false;
  v4l2_pix_format pix{};
  uint32_t cur_fps = 30;
  struct Buf {
    std::vector<uint8_t> mem;
    bool queued = false, done = false, mapped = false;
    v4l2_buffer meta{};
  };
  std::vector<Buf> bufs;
  std::deque<uint32_t> incoming, done_q;
  uint32_t sequence = 0, dropped = 0, munmaps = 0, closes = 0;

  // Fills the next incoming buffer with `value` and moves it to the done queue.
  bool produce(uint8_t value, uint64_t stamp_us, bool error = false, uint32_t short_by = 0) {
    if (!streaming || incoming.empty()) {
      ++dropped;
      return false;
    }
    const uint32_t i = incoming.front();
    incoming.pop_front();
    Buf& b = bufs[i];
    std::memset(b.mem.data(), value, b.mem.size());
    b.queued = false;
    b.done = true;
    b.meta.bytesused = pix.sizeimage - short_by;
    b.meta.flags = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC | (error ? V4L2_BUF_FLAG_ERROR : 0);
    b.meta.timestamp.tv_sec = long(stamp_us / 1000000);
    b.meta.timestamp.tv_usec = long(stamp_us % 1000000);
    b.meta.sequence = sequence++;
    done_q.push_back(i);
    return true;
  }
  size_t queued_count() const { return incoming.size(); }

  int open(const char* p, int) override {
    if (path != p) return errno = ENOENT, -1;
    open_ = true;
    return kFd;
  }
  int close(int) override {
    ++closes;
    open_ = false;
    return 0;
  }
  void* mmap(size_t length, int, off_t offset) override {
    const size_t i = size_t(offset) / 4096;
    if (unplugged) return errno = ENODEV, MAP_FAILED;
    if (size_t(offset) % 4096 || i >= bufs.size() || length > bufs[i].mem.size())
      return errno = EINVAL, MAP_FAILED;
    bufs[i].mapped = true;
    return bufs[i].mem.data();
  }
  int munmap(void* addr, size_t) override {
    for (Buf& b : bufs)
      if (b.mem.data() == addr) b.mapped = false;
    ++munmaps;
    return 0;
  }
  int ioctl(int fd, unsigned long req, void* arg) override {
    if (fd != kFd || !open_) return errno = EBADF, -1;
    if (unplugged) return errno = ENODEV, -1;
    switch (req) {
      case VIDIOC_QUERYCAP: {
        auto* c = static_cast<v4l2_capability*>(arg);
        std::memset(c, 0, sizeof *c);
        c->capabilities = caps | V4L2_CAP_DEVICE_CAPS;
        c->device_caps = caps;
        return 0;
      }
      case VIDIOC_ENUM_FMT: {
        auto* d = static_cast<v4l2_fmtdesc*>(arg);
        if (d->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || d->index >= formats.size())
          return errno = EINVAL, -1;
        d->pixelformat = formats[d->index];
        return 0;
      }
      case VIDIOC_S_FMT:
        return s_fmt(static_cast<v4l2_format*>(arg));
      case VIDIOC_G_PARM:
      case VIDIOC_S_PARM:
        return parm(req == VIDIOC_S_PARM, static_cast<v4l2_streamparm*>(arg));
      case VIDIOC_REQBUFS:
        return reqbufs(static_cast<v4l2_requestbuffers*>(arg));
      case VIDIOC_QUERYBUF:
      case VIDIOC_QBUF:
      case VIDIOC_DQBUF:
        return buffer_ioctl(req, static_cast<v4l2_buffer*>(arg));
      case VIDIOC_STREAMON:
        if (bufs.empty()) return errno = EINVAL, -1;
        streaming = true;
        return 0;
      case VIDIOC_STREAMOFF:
        streaming = false;
        incoming.clear();
        done_q.clear();
        for (Buf& b : bufs)
          b.queued = b.done = false;
        return 0;
    }
    return errno = ENOTTY, -1;
  }

 private:
  uint32_t bpp(uint32_t f) const { return f == V4L2_PIX_FMT_YUYV ? 2 : 1; }
  int s_fmt(v4l2_format* f) {
    if (streaming) return errno = EBUSY, -1;
    v4l2_pix_format& p = f->fmt.pix;
    bool known = false;
    for (uint32_t x : formats)
      known = known || x == p.pixelformat;
    if (!known) p.pixelformat = formats.front();
    // Nearest supported size (by area difference), as drivers do.
    auto best = sizes.front();
    for (auto s : sizes) {
      const long d = std::labs(long(s.first * s.second) - long(p.width * p.height));
      const long db = std::labs(long(best.first * best.second) - long(p.width * p.height));
      if (d < db) best = s;
    }
    p.width = best.first;
    p.height = best.second;
    p.bytesperline = p.width * bpp(p.pixelformat) + row_padding;
    p.sizeimage = p.bytesperline * p.height;
    p.field = V4L2_FIELD_NONE;
    pix = p;
    return 0;
  }
  int parm(bool set, v4l2_streamparm* s) {
    if (s->type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return errno = EINVAL, -1;
    auto& c = s->parm.capture;
    if (set && timeperframe && c.timeperframe.numerator) {
      const double want = double(c.timeperframe.denominator) / c.timeperframe.numerator;
      uint32_t best = fps.front();
      for (uint32_t r : fps)
        if (std::abs(double(r) - want) < std::abs(double(best) - want)) best = r;
      cur_fps = best;
    }
    std::memset(&c, 0, sizeof c);
    c.capability = timeperframe ? V4L2_CAP_TIMEPERFRAME : 0;
    c.timeperframe.numerator = 1;
    c.timeperframe.denominator = cur_fps;
    return 0;
  }
  int reqbufs(v4l2_requestbuffers* r) {
    if (r->memory != V4L2_MEMORY_MMAP) return errno = EINVAL, -1;
    if (streaming) return errno = EBUSY, -1;
    for (const Buf& b : bufs)
      if (b.mapped) return errno = EBUSY, -1;
    bufs.clear();
    incoming.clear();
    done_q.clear();
    r->count = std::min(r->count, max_buffers);
    bufs.resize(r->count);
    for (uint32_t i = 0; i < r->count; ++i) {
      bufs[i].mem.assign(pix.sizeimage, 0);
      bufs[i].meta.index = i;
      bufs[i].meta.length = pix.sizeimage;
      bufs[i].meta.m.offset = i * 4096;
    }
    return 0;
  }
  int buffer_ioctl(unsigned long req, v4l2_buffer* b) {
    if (b->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || b->memory != V4L2_MEMORY_MMAP)
      return errno = EINVAL, -1;
    if (req == VIDIOC_DQBUF) {
      if (!streaming) return errno = EINVAL, -1;
      if (done_q.empty()) return errno = EAGAIN, -1;
      const uint32_t i = done_q.front();
      done_q.pop_front();
      bufs[i].done = false;
      *b = bufs[i].meta;
      b->type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      b->memory = V4L2_MEMORY_MMAP;
      return 0;
    }
    if (b->index >= bufs.size()) return errno = EINVAL, -1;
    Buf& buf = bufs[b->index];
    if (req == VIDIOC_QUERYBUF) {
      b->length = buf.meta.length;
      b->m.offset = buf.meta.m.offset;
      return 0;
    }
    if (buf.queued || buf.done) return errno = EINVAL, -1;  // already the driver's
    buf.queued = true;
    incoming.push_back(b->index);
    return 0;
  }
};

}  // namespace tandem::test
