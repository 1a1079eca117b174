#include "tandem/sitl/udp_relay.hpp"

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace tandem::sitl {

namespace {

sockaddr_in address(const std::string& a, uint16_t port) {
  sockaddr_in s{};
  s.sin_family = AF_INET;
  s.sin_port = htons(port);
  if (::inet_pton(AF_INET, a.c_str(), &s.sin_addr) != 1)
    throw std::runtime_error("UDP relay: bad address " + a);
  return s;
}

int udp_socket(const sockaddr_in& bind_to) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0 || ::bind(fd, reinterpret_cast<const sockaddr*>(&bind_to), sizeof bind_to) != 0)
    throw std::runtime_error(std::string("UDP relay: bind: ") + std::strerror(errno));
  return fd;
}

}  // namespace

UdpRelay::UdpRelay(const std::string& listen_address, const std::string& emulator_address,
                   uint16_t emulator_port, std::unique_ptr<PacketImpairment> to_proxy)
    : impair_(std::move(to_proxy)) {
  down_ = udp_socket(address(listen_address, 0));
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(down_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  up_ = udp_socket(address(listen_address, 0));
  const sockaddr_in emu = address(emulator_address, emulator_port);
  if (::connect(up_, reinterpret_cast<const sockaddr*>(&emu), sizeof emu) != 0)
    throw std::runtime_error(std::string("UDP relay: connect: ") + std::strerror(errno));
}

UdpRelay::~UdpRelay() {
  ::close(down_);
  ::close(up_);
}

void UdpRelay::from_proxy() {
  uint8_t buf[65536];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  ssize_t n;
  while ((n = ::recvfrom(down_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len)) >=
         0) {
    proxy_ = from;  // a restarted proxy has a new port
    have_proxy_ = true;
    (void)!::send(up_, buf, size_t(n), 0);
    len = sizeof from;
  }
}

void UdpRelay::from_emulator() {
  uint8_t buf[65536];
  ssize_t n;
  while ((n = ::recv(up_, buf, sizeof buf, 0)) >= 0) {
    if (!have_proxy_) continue;
    std::vector<std::vector<uint8_t>> out;
    if (impair_) {
      out = impair_->on_datagram(std::vector<uint8_t>(buf, buf + n));
    } else {
      out.emplace_back(buf, buf + n);
    }
    for (const auto& d : out)
      (void)!::sendto(down_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&proxy_),
                      sizeof proxy_);
  }
}

}  // namespace tandem::sitl
