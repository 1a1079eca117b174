// Raw 8N1 serial port through termios: works on real UARTs and on ptys (tests).
#pragma once

#include <cstdint>
#include <string>

namespace tandem::proxy {

// Opens `path` non-blocking, raw 8N1 at `baud`, no flow control. Returns the fd, or -1
// with *error set ("cannot open /dev/ttyX: No such file or directory").
int open_serial(const std::string& path, uint32_t baud, std::string* error);

}  // namespace tandem::proxy
