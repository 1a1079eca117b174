// Flashing the leader firmware with avrdude (7.1 has no dry-run programmer, so the dry
// run is ours: the exact command, printed instead of run).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tandem::flash {

struct FlashOptions {
  std::string avrdude = "avrdude";
  std::string programmer = "arduino";  // avrdude -c: a serial bootloader by default
  std::string port;                    // avrdude -P; empty: default_port(programmer)
  std::string part = "m1284p";         // avrdude -p
  unsigned baud = 115200;              // avrdude -b (serial programmers; 0: leave out)
  std::string hex = "build/avr/bin/leader.hex";
  bool verify = true;  // false: -V
};

// The avrdude argument vector (argv[0] first).
std::vector<std::string> avrdude_command(const FlashOptions& o);

// The command as one line for a POSIX shell (arguments quoted where needed).
std::string shell_line(const std::vector<std::string>& argv);

// Programmers that reach the target over a USB interface of their own (usbasp, usbtiny,
// avrisp2, atmelice_isp, ...): no serial device to check.
bool usb_programmer(const std::string& programmer);
// "usb" for those, else /dev/ttyUSB0.
std::string default_port(const std::string& programmer);
// The port avrdude is given: the option, or the programmer's default.
std::string port_of(const FlashOptions& o);

// Programmers that talk to a serial bootloader in the part's boot section (arduino:
// STK500v1, urclock): the image must leave that section free.
bool serial_bootloader(const std::string& programmer);
// The leader's boot section with a serial bootloader: 512 words (hfuse 0xD6,
// docs/hardware.md).
constexpr uint32_t kBootSectionBytes = 1024;
// Flash the image may use: the part's flash, less the boot section for a serial
// bootloader; 0 for an unknown part.
uint32_t writable_flash_bytes(const FlashOptions& o);

// Why flashing cannot start, or nothing: no programmer or part, a serial port that does
// not exist, cannot be opened (permissions, busy) or is not a terminal device; a hex
// file that does not exist, is not valid Intel hex, or does not fit writable_flash_bytes()
// (an unknown part is an error there too). Checked before avrdude runs, which would
// otherwise fail late (a silent port retries for about a minute); the dry run checks the
// image as well.
std::optional<std::string> check_port(const FlashOptions& o);
std::optional<std::string> check_hex(const FlashOptions& o);

// Runs avrdude with the arguments (no shell); its exit status, or -1 when it could not be
// started (message in *error).
int run(const std::vector<std::string>& argv, std::string* error);

}  // namespace tandem::flash
