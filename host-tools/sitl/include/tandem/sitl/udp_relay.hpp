// A UDP relay between a drone-proxy and its emulator's port (navdata or AT): whatever the
// proxy sends goes to the emulator; what the emulator answers goes back to the proxy,
// through a PacketImpairment (navdata loss and reordering). Driven by the supervisor's
// poll loop.
#pragma once

#include <netinet/in.h>
#include <stdint.h>

#include <memory>
#include <string>

#include "tandem/sitl/impairments.hpp"

namespace tandem::sitl {

class UdpRelay {
 public:
  // Listens on listen_address:0 (see port()); forwards to emulator_address:emulator_port.
  UdpRelay(const std::string& listen_address, const std::string& emulator_address,
           uint16_t emulator_port, std::unique_ptr<PacketImpairment> to_proxy);
  ~UdpRelay();
  UdpRelay(const UdpRelay&) = delete;
  UdpRelay& operator=(const UdpRelay&) = delete;

  uint16_t port() const { return port_; }
  int proxy_fd() const { return down_; }
  int emulator_fd() const { return up_; }
  void from_proxy();
  void from_emulator();
  const PacketImpairment* impairment() const { return impair_.get(); }

 private:
  int down_ = -1, up_ = -1;
  uint16_t port_ = 0;
  sockaddr_in proxy_{};
  bool have_proxy_ = false;
  std::unique_ptr<PacketImpairment> impair_;
};

}  // namespace tandem::sitl
