// drone-proxy: the thin runtime around tandem::proxy::ProxyCore. Two connected UDP
// sockets (navdata, AT) to the drone's numeric address, a termios serial port, one
// poll loop on the monotonic clock. No name lookups, no listening socket: both sockets
// are bound to the local address that routes to the drone (loopback for a loopback
// drone) and connected, so the kernel only delivers the drone's datagrams.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

#include "tandem/proxy/latency_histogram.hpp"
#include "tandem/proxy/proxy_args.hpp"
#include "tandem/proxy/proxy_core.hpp"
#include "termios_serial.hpp"

namespace {

using tandem::proxy::ProxyArgs;
using tandem::proxy::ProxyConfig;
using tandem::proxy::ProxyCore;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

uint64_t monotonic_us() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000ull + static_cast<uint64_t>(ts.tv_nsec) / 1000;
}

uint64_t g_start_us = 0;
void log_line(const std::string& s) {
  const double t = static_cast<double>(monotonic_us() - g_start_us) / 1e6;
  std::fprintf(stderr, "drone-proxy: [%9.3f] %s\n", t, s.c_str());
}

[[noreturn]] void die(const std::string& s) {
  std::fprintf(stderr, "drone-proxy: %s\n", s.c_str());
  std::exit(2);
}

// A UDP socket bound to the local address that routes to `drone` and connected to
// drone:port (connect() on UDP sends nothing).
int connected_udp(const sockaddr_in& drone, uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) die(std::string("socket: ") + std::strerror(errno));
  sockaddr_in peer = drone;
  peer.sin_port = htons(port);
  // Find the local address with a throw-away connect, then bind to it explicitly.
  const int probe = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in local{};
  socklen_t len = sizeof local;
  if (probe < 0 || ::connect(probe, reinterpret_cast<const sockaddr*>(&peer), sizeof peer) != 0 ||
      ::getsockname(probe, reinterpret_cast<sockaddr*>(&local), &len) != 0) {
    die("no route to the drone at " + std::string(inet_ntoa(drone.sin_addr)) + ": " +
        std::strerror(errno));
  }
  ::close(probe);
  local.sin_port = 0;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0)
    die(std::string("bind: ") + std::strerror(errno));
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&peer), sizeof peer) != 0)
    die(std::string("connect: ") + std::strerror(errno));
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  return fd;
}

// The whole config file. fopen() opens a directory and fread() then returns nothing,
// which would read as an empty config: only a regular file of sane size is taken.
std::string read_file(const std::string& path) {
  constexpr off_t kMaxConfigBytes = 1 << 20;
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) die("cannot read config " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(::fileno(f), &st) != 0 || !S_ISREG(st.st_mode))
    die("cannot read config " + path + ": not a regular file");
  if (st.st_size > kMaxConfigBytes) die("cannot read config " + path + ": larger than 1 MiB");
  std::string s;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0 && s.size() <= size_t(kMaxConfigBytes))
    s.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) die("cannot read config " + path + ": read error");
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  g_start_us = monotonic_us();
  ProxyArgs args;
  const std::string err = tandem::proxy::parse_proxy_args(argc, argv, &args);
  if (!err.empty()) {
    std::fprintf(stderr, "drone-proxy: %s\n\n%s", err.c_str(), tandem::proxy::kProxyUsage);
    return 2;
  }
  if (args.help) {
    std::fputs(tandem::proxy::kProxyUsage, stdout);
    return 0;
  }
  ProxyConfig config;
  if (!args.config_file.empty()) {
    const auto errors = tandem::proxy::parse_config_text(config, read_file(args.config_file));
    if (!errors.empty()) {
      for (const auto& e : errors)
        std::fprintf(stderr, "drone-proxy: %s: %s\n", args.config_file.c_str(), e.c_str());
      return 2;
    }
  }
  if (args.rate_given) config.rate_hz = args.rate_hz;
  if (args.verbose) config.verbose = true;
  const std::string invalid = tandem::proxy::validate(config);
  if (!invalid.empty()) die("bad configuration: " + invalid);

  sockaddr_in drone{};
  drone.sin_family = AF_INET;
  if (::inet_pton(AF_INET, args.drone.c_str(), &drone.sin_addr) != 1)
    die("--drone '" + args.drone + "' is not a numeric IPv4 address");

  std::string serial_error;
  int serial = tandem::proxy::open_serial(args.serial, args.baud, &serial_error);
  if (serial < 0) die(serial_error);
  const int nav = connected_udp(drone, args.navdata_port);
  const int at = connected_udp(drone, args.at_port);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);

  log_line("serial " + args.serial + " at " + std::to_string(args.baud) + " baud, drone " +
           args.drone + " navdata " + std::to_string(args.navdata_port) + " AT " +
           std::to_string(args.at_port) + ", NavState at most " +
           (config.rate_hz > 0 ? std::to_string(static_cast<int>(config.rate_hz)) + " Hz"
                               : std::string("every packet")));

  ProxyCore core(config, monotonic_us());
  // Datagram received -> NavState frame written, per frame (reported in the statistics).
  tandem::proxy::LatencyHistogram latency;
  auto stats_line = [&] {
    const auto& ns = core.navdata().stats();
    const auto& ps = core.stats();
    return "navdata " + std::to_string(ns.accepted) + " ok, " + std::to_string(ns.rejected) +
           " rejected, " + std::to_string(ns.stale) + " stale, " + std::to_string(ns.handshakes) +
           " handshakes; NavState " + std::to_string(ps.navstate_queued) + " queued, " +
           std::to_string(ps.navstate_decimated) + " decimated, " +
           std::to_string(core.serial_out().dropped()) + " dropped (serial busy); relay " +
           std::to_string(latency.count()) + " frames p50 " +
           std::to_string(latency.quantile_us(0.5)) + " us p99 " +
           std::to_string(latency.quantile_us(0.99)) + " us max " +
           std::to_string(latency.max_us()) + " us; Command " + std::to_string(ps.commands_ok) +
           " ok, " + std::to_string(core.serial_in().errors()) + " bad frames; AT " +
           std::to_string(ps.at_datagrams) + " datagrams";
  };
  uint8_t buf[4096];
  uint64_t serial_retry_us = 0;
  uint64_t next_stats_us = monotonic_us() + 10000000ull;
  bool at_error_logged = false;
  while (!g_stop) {
    uint64_t now = monotonic_us();
    core.tick(now);
    if (core.take_wake_request()) {
      if (::send(nav, tandem::proxy::NavdataClient::kWakeDatagram, 4, 0) < 0 && config.verbose)
        log_line(std::string("navdata wake-up: ") + std::strerror(errno));
    }
    std::string datagram;
    while (core.take_at_datagram(&datagram)) {
      if (::send(at, datagram.data(), datagram.size(), 0) < 0) {
        if (!at_error_logged) log_line(std::string("AT send: ") + std::strerror(errno));
        at_error_logged = true;
      } else {
        at_error_logged = false;
      }
    }
    // Serial output: write what the port takes now, never wait for it.
    bool want_out = false;
    if (serial >= 0) {
      size_t n = 0;
      while (const uint8_t* p = core.serial_out().peek(&n)) {
        const ssize_t w = ::write(serial, p, n);
        if (w <= 0) {
          want_out = true;
          break;
        }
        uint64_t rx_us = 0;
        if (core.serial_out().consume(static_cast<size_t>(w), &rx_us))
          latency.add(monotonic_us() - rx_us);
      }
    }
    for (const auto& line : core.take_log())
      log_line(line);
    if (config.verbose && now >= next_stats_us) {
      log_line("stats: " + stats_line());
      next_stats_us = now + 10000000ull;
    }

    pollfd fds[3] = {{nav, POLLIN, 0}, {at, POLLIN, 0}, {serial, POLLIN, 0}};
    if (want_out) fds[2].events |= POLLOUT;
    const int nfds = serial >= 0 ? 3 : 2;
    now = monotonic_us();
    uint64_t deadline = core.next_deadline_us();
    if (serial < 0) deadline = std::min(deadline, serial_retry_us);
    const int timeout_ms =
        deadline <= now ? 0
                        : static_cast<int>(std::min<uint64_t>((deadline - now + 999) / 1000, 1000));
    if (::poll(fds, static_cast<nfds_t>(nfds), timeout_ms) < 0 && errno != EINTR)
      die(std::string("poll: ") + std::strerror(errno));
    now = monotonic_us();
    if (fds[0].revents & (POLLIN | POLLERR)) {
      // One datagram per wake-up: a further one makes poll() return at once, and the
      // common case (one pending) saves the recv() that would only say EAGAIN.
      // ECONNREFUSED is an ICMP port unreachable: the drone is not (yet) there.
      const ssize_t n = ::recv(nav, buf, sizeof buf, 0);
      if (n > 0) core.on_navdata_datagram(now, buf, static_cast<size_t>(n));
    }
    if (fds[1].revents & (POLLIN | POLLERR)) {
      // Nothing is expected on the AT socket; drain datagrams and pending ICMP errors.
      while (::recv(at, buf, sizeof buf, 0) >= 0 || errno == ECONNREFUSED) {
      }
    }
    if (serial >= 0 && (fds[2].revents & POLLIN)) {
      ssize_t n;
      while ((n = ::read(serial, buf, sizeof buf)) > 0)
        core.on_serial_bytes(now, buf, static_cast<size_t>(n));
    }
    if (serial >= 0 && (fds[2].revents & (POLLHUP | POLLERR | POLLNVAL)) &&
        !(fds[2].revents & POLLIN)) {
      // The other end went away (pty master closed, adapter unplugged): reopen later.
      log_line("serial " + args.serial + " hung up; retrying every 500 ms");
      ::close(serial);
      serial = -1;
      serial_retry_us = now + 500000;
    }
    if (serial < 0 && now >= serial_retry_us) {
      serial = tandem::proxy::open_serial(args.serial, args.baud, &serial_error);
      if (serial >= 0) log_line("serial " + args.serial + " reopened");
      serial_retry_us = now + 500000;
    }
  }
  log_line("stopping: " + stats_line());
  return 0;
}
