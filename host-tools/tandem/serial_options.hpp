// The serial-port options of every verb that opens a port (send, monitor, param): the
// same names everywhere, --serial (as drone-proxy and the follower call it; --port and
// -P, as flash calls it, are accepted too) and --baud (-b), checked against the one baud
// table of the serial layer (tandem/posix/serial_port.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "tandem/posix/serial_port.hpp"

namespace tandem::cli {

struct PortOptions {
  std::string device;  // empty: required
  uint32_t baud = 115200;
};

// `what` says what the port is wired to ("the drone-proxy's serial port").
void add_port_options(CLI::App* verb, PortOptions& o, const std::string& what);

// Opens the port; a port that cannot be opened is a Failure (Exit::Failed) naming it.
posix::SerialPort open_port(const PortOptions& o);

}  // namespace tandem::cli
