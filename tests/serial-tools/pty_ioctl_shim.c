/* Test-only LD_PRELOAD shim: libserialport's sp_open() insists on the modem-control
 * ioctls (TIOCMGET/TIOCMSET/TIOCMBIS/TIOCMBIC), which ptys do not have (ENOTTY). This
 * forwards every ioctl to libc and fakes only those four when the device says ENOTTY
 * (modem lines read as 0, writes ignored), so `tandem send/monitor` can be tested on
 * ptys. Real serial adapters never need it. See toolchain.md section 6. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdarg.h>
#include <sys/ioctl.h>

int ioctl(int fd, unsigned long request, ...) {
  static int (*real)(int, unsigned long, ...) = 0;
  va_list ap;
  va_start(ap, request);
  void* arg = va_arg(ap, void*);
  va_end(ap);
  if (!real) real = (int (*)(int, unsigned long, ...))dlsym(RTLD_NEXT, "ioctl");
  int r = real(fd, request, arg);
  if (r < 0 && errno == ENOTTY &&
      (request == TIOCMGET || request == TIOCMSET || request == TIOCMBIS || request == TIOCMBIC)) {
    if (request == TIOCMGET && arg) *(int*)arg = 0;
    errno = 0;
    return 0;
  }
  return r;
}
