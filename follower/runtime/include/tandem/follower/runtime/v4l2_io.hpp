// The seam between the V4L2 source and the kernel: the five system calls it makes.
// SystemV4l2Io calls the kernel; tests pass a fake device that implements the V4L2
// ioctl semantics (format negotiation, buffer queues, errno values) in memory.
#pragma once

#include <stddef.h>
#include <sys/types.h>

namespace tandem::follower::runtime {

class V4l2Io {
 public:
  virtual ~V4l2Io() = default;
  // Same contracts as the system calls: -1 / MAP_FAILED with errno set on failure.
  virtual int open(const char* path, int flags) = 0;
  virtual int close(int fd) = 0;
  virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
  virtual void* mmap(size_t length, int fd, off_t offset) = 0;
  virtual int munmap(void* addr, size_t length) = 0;
};

class SystemV4l2Io final : public V4l2Io {
 public:
  int open(const char* path, int flags) override;
  int close(int fd) override;
  int ioctl(int fd, unsigned long request, void* arg) override;  // retries on EINTR
  void* mmap(size_t length, int fd, off_t offset) override;
  int munmap(void* addr, size_t length) override;
};

}  // namespace tandem::follower::runtime
