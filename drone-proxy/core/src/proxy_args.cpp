#include "tandem/proxy/proxy_args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "tandem/posix/serial_port.hpp"

namespace tandem::proxy {

const char* const kProxyUsage =
    "usage: drone-proxy --serial DEV [--baud 115200] [--drone 192.168.1.1]\n"
    "                   [--navdata-port 5554] [--at-port 5556] [--rate HZ]\n"
    "                   [--config FILE] [--verbose] [--help]\n"
    "\n"
    "Bridges an AR.Drone (navdata from UDP 5554, AT commands to UDP 5556) and a serial\n"
    "port speaking the Tandem protocol: NavState frames out, Command frames in.\n"
    "\n"
    "  --serial DEV        serial device (1.0: /dev/ttyPA0, 2.0: /dev/ttyO3)\n"
    "  --baud N            9600 19200 38400 57600 115200 230400 460800 921600\n"
    "  --drone ADDR        the drone's numeric IPv4 address\n"
    "  --navdata-port N    the drone's navdata port\n"
    "  --at-port N         the drone's AT command port\n"
    "  --rate HZ           most NavState frames per second (0: every packet; default 100)\n"
    "  --config FILE       key = value settings (see docs/drone-proxy.md)\n"
    "  --verbose           log the handshake, rejected packets and periodic statistics\n"
    "\n"
    "Failsafe: no valid Command for 300 ms -> hover, for 2 s -> land. Logs go to stderr.\n";

bool is_ipv4_literal(const std::string& s) {
  int parts = 0;
  size_t i = 0;
  while (parts < 4) {
    if (i >= s.size() || s[i] < '0' || s[i] > '9') return false;
    unsigned v = 0;
    size_t digits = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
      v = v * 10 + static_cast<unsigned>(s[i] - '0');
      if (++digits > 3 || v > 255) return false;
      ++i;
    }
    ++parts;
    if (parts < 4) {
      if (i >= s.size() || s[i] != '.') return false;
      ++i;
    }
  }
  return i == s.size();
}

bool is_supported_baud(uint32_t b) {
  return posix::supported_baud(b);
}

namespace {
bool parse_uint(const std::string& v, unsigned long max, unsigned long* out) {
  if (v.empty() || v[0] < '0' || v[0] > '9') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long n = std::strtoul(v.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || n > max) return false;
  *out = n;
  return true;
}
}  // namespace

std::string parse_proxy_args(int argc, const char* const* argv, ProxyArgs* out) {
  ProxyArgs a;
  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    if (opt == "--help" || opt == "-h") {
      a.help = true;
      continue;
    }
    if (opt == "--verbose" || opt == "-v") {
      a.verbose = true;
      continue;
    }
    std::string name = opt, value;
    const auto eq = opt.find('=');
    if (opt.rfind("--", 0) == 0 && eq != std::string::npos) {
      name = opt.substr(0, eq);
      value = opt.substr(eq + 1);
    } else {
      if (name != "--serial" && name != "--baud" && name != "--drone" && name != "--navdata-port" &&
          name != "--at-port" && name != "--rate" && name != "--config")
        return "unknown argument '" + opt + "'";
      if (i + 1 >= argc) return name + " needs a value";
      value = argv[++i];
    }
    unsigned long n = 0;
    if (name == "--serial") {
      if (value.empty()) return "--serial needs a device path";
      a.serial = value;
    } else if (name == "--baud") {
      if (!parse_uint(value, 4000000, &n) || !is_supported_baud(static_cast<uint32_t>(n)))
        return "unsupported --baud '" + value + "'";
      a.baud = static_cast<uint32_t>(n);
    } else if (name == "--drone") {
      if (!is_ipv4_literal(value))
        return "--drone '" + value + "' is not a numeric IPv4 address (no name lookups)";
      a.drone = value;
    } else if (name == "--navdata-port" || name == "--at-port") {
      if (!parse_uint(value, 65535, &n) || n == 0)
        return "bad " + name + " '" + value + "' (1..65535)";
      (name == "--at-port" ? a.at_port : a.navdata_port) = static_cast<uint16_t>(n);
    } else if (name == "--rate") {
      char* end = nullptr;
      const double r = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(r) || r < 0 || r > 1000)
        return "bad --rate '" + value + "' (0..1000 Hz, 0: every packet)";
      a.rate_hz = r;
      a.rate_given = true;
    } else if (name == "--config") {
      a.config_file = value;
    } else {
      return "unknown argument '" + opt + "'";
    }
  }
  if (!a.help && a.serial.empty()) return "--serial DEV is required";
  *out = a;
  return "";
}

}  // namespace tandem::proxy
