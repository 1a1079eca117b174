#include "serial_options.hpp"

#include "verbs.hpp"

namespace tandem::cli {

void add_port_options(CLI::App* verb, PortOptions& o, const std::string& what) {
  auto* dev = verb->add_option("--serial,--port,-P", o.device, "Serial device: " + what);
  if (o.device.empty())
    dev->required();
  else
    dev->capture_default_str();
  verb->add_option("--baud,-b", o.baud,
                   "Baud rate (" + std::string(posix::supported_bauds_text()) + ")")
      ->capture_default_str()
      ->check([](const std::string& s) {
        char* end = nullptr;
        const unsigned long b = std::strtoul(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || !posix::supported_baud(static_cast<uint32_t>(b)))
          return posix::unsupported_baud_message(static_cast<uint32_t>(b));
        return std::string();
      });
}

posix::SerialPort open_port(const PortOptions& o) {
  try {
    return posix::SerialPort(o.device, o.baud);
  } catch (const posix::SerialError& e) {
    throw Failure(e.what(), Exit::Failed);
  }
}

}  // namespace tandem::cli
