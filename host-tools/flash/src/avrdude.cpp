#include "tandem/flash/avrdude.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "tandem/flash/intel_hex.hpp"

extern char** environ;

namespace tandem::flash {

namespace {

// Programmers that reach the target over their own USB interface (avrdude -c ? lists
// them); everything else here is a serial device.
constexpr const char* kUsbProgrammers[] = {
    "usbasp",       "usbtiny",    "avrisp2",      "avrispmkII", "atmelice",
    "atmelice_isp", "dragon_isp", "jtag2isp",     "jtag3isp",   "pickit2",
    "pickit4_isp",  "snap_isp",   "xplainedmini", "flip1",      "flip2"};

bool safe_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::strchr("/._-:=+,@%", c) != nullptr;
}

}  // namespace

std::vector<std::string> avrdude_command(const FlashOptions& o) {
  const std::string port = port_of(o);
  std::vector<std::string> a = {o.avrdude, "-p", o.part, "-c", o.programmer, "-P", port};
  if (o.baud != 0 && port.rfind("usb", 0) != 0) {
    a.push_back("-b");
    a.push_back(std::to_string(o.baud));
  }
  if (!o.verify) a.push_back("-V");
  a.push_back("-U");
  a.push_back("flash:w:" + o.hex + ":i");
  return a;
}

std::string shell_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& arg : argv) {
    if (!line.empty()) line += ' ';
    bool plain = !arg.empty();
    for (char c : arg)
      plain = plain && safe_char(c);
    if (plain) {
      line += arg;
      continue;
    }
    line += '\'';
    for (char c : arg) {
      if (c == '\'')
        line += "'\\''";
      else
        line += c;
    }
    line += '\'';
  }
  return line;
}

bool serial_bootloader(const std::string& programmer) {
  return programmer == "arduino" || programmer == "urclock";
}

bool usb_programmer(const std::string& programmer) {
  for (const char* p : kUsbProgrammers)
    if (programmer == p) return true;
  return false;
}

std::string default_port(const std::string& programmer) {
  return usb_programmer(programmer) ? "usb" : "/dev/ttyUSB0";
}

std::string port_of(const FlashOptions& o) {
  return o.port.empty() ? default_port(o.programmer) : o.port;
}

std::optional<std::string> check_port(const FlashOptions& o) {
  if (o.programmer.empty()) return "no programmer given (avrdude -c, e.g. arduino or usbasp)";
  if (o.part.empty()) return "no part given (avrdude -p, e.g. m1284p)";
  const std::string port = port_of(o);
  if (port.rfind("usb", 0) == 0) return std::nullopt;  // avrdude finds the USB device
  struct stat st;
  if (::stat(port.c_str(), &st) != 0) {
    return "serial port " + port +
           " does not exist (is the programmer plugged in? set PORT=... or --port)";
  }
  const int fd = ::open(port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    const int e = errno;
    std::string hint = e == EACCES  ? " (permissions: join the dialout group, or use sudo)"
                       : e == EBUSY ? " (in use by another program?)"
                                    : "";
    return "cannot open serial port " + port + ": " + std::strerror(e) + hint;
  }
  termios t;
  const bool tty = ::tcgetattr(fd, &t) == 0;
  ::close(fd);
  if (!tty)
    return port + " is not a serial port (a terminal device such as /dev/ttyUSB0 or /dev/ttyACM0)";
  return std::nullopt;
}

uint32_t writable_flash_bytes(const FlashOptions& o) {
  const uint32_t flash = part_flash_bytes(o.part);
  return serial_bootloader(o.programmer) && flash > kBootSectionBytes ? flash - kBootSectionBytes
                                                                      : flash;
}

std::optional<std::string> check_hex(const FlashOptions& o) {
  struct stat st;
  if (::stat(o.hex.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    return "firmware image " + o.hex + " not found (build it first: make firmware)";
  // A full 128 KiB image is about 360 KiB of hex text.
  if (st.st_size > 4 * 1024 * 1024) return "firmware image " + o.hex + " is not an Intel hex file";
  std::ifstream in(o.hex, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) return "cannot read firmware image " + o.hex;
  const HexParse hex = parse_intel_hex(text.str());
  if (!hex.extent) return "firmware image " + o.hex + " is not valid Intel hex: " + hex.error;
  if (hex.extent->data_bytes == 0) return "firmware image " + o.hex + " holds no data";
  const uint32_t room = writable_flash_bytes(o);
  if (room == 0)
    return "unknown part '" + o.part + "' (the leader firmware is built for m1284p or m644p)";
  if (hex.extent->end > room) {
    return "firmware image " + o.hex + " does not fit: it ends at byte " +
           std::to_string(hex.extent->end) + ", the " + o.part + " has " + std::to_string(room) +
           " bytes of flash" +
           (serial_bootloader(o.programmer) ? " below its 1 KiB bootloader" : "") +
           (part_flash_bytes(o.part) == 64u * 1024
                ? " (the 644P image: make firmware-644p, build/avr-644p/bin/leader.hex)"
                : "");
  }
  return std::nullopt;
}

int run(const std::vector<std::string>& argv, std::string* error) {
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (rc != 0) {
    if (error != nullptr) *error = "cannot run " + argv[0] + ": " + std::strerror(rc);
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      if (error != nullptr) *error = std::string("waiting for avrdude: ") + std::strerror(errno);
      return -1;
    }
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace tandem::flash
