#include "tandem/follower/runtime/v4l2_io.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>

namespace tandem::follower::runtime {

int SystemV4l2Io::open(const char* path, int flags) {
  return ::open(path, flags);
}
int SystemV4l2Io::close(int fd) {
  return ::close(fd);
}
int SystemV4l2Io::ioctl(int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r == -1 && errno == EINTR);
  return r;
}
void* SystemV4l2Io::mmap(size_t length, int fd, off_t offset) {
  return ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, offset);
}
int SystemV4l2Io::munmap(void* addr, size_t length) {
  return ::munmap(addr, length);
}

}  // namespace tandem::follower::runtime
