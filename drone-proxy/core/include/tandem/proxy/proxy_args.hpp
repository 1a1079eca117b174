// drone-proxy's command line, parsed without I/O (so it is unit-tested on the host).
#pragma once

#include <cstdint>
#include <string>

#include "tandem/proxy/proxy_config.hpp"

namespace tandem::proxy {

struct ProxyArgs {
  std::string serial;                 // --serial DEV (required)
  uint32_t baud = 115200;             // --baud: the drones' debug consoles run at 115200
  std::string drone = "192.168.1.1";  // --drone: numeric IPv4 only (no name lookups)
  uint16_t navdata_port = 5554;       // --navdata-port
  uint16_t at_port = 5556;            // --at-port
  std::string config_file;            // --config FILE (key = value)
  bool rate_given = false;            // --rate overrides the config file
  double rate_hz = 100;
  bool verbose = false;  // --verbose
  bool help = false;     // --help
};

extern const char* const kProxyUsage;

// Returns "" on success, else an error message naming the bad argument.
std::string parse_proxy_args(int argc, const char* const* argv, ProxyArgs* out);
// Whether `s` is a dotted-quad IPv4 address (a.b.c.d, each 0..255).
bool is_ipv4_literal(const std::string& s);
// Whether `baud` is a rate the runtime can set with termios.
bool is_supported_baud(uint32_t baud);

}  // namespace tandem::proxy
