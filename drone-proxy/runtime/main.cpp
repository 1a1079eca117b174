// drone-proxy: the thin runtime around tandem::proxy::ProxyCore. Two connected UDP
// sockets (navdata, AT) to the drone's numeric address, the serial port (the one
// termios layer, tandem/posix), one poll loop on the monotonic clock. No name lookups,
// no listening socket: both sockets are bound to the local address that routes to the
// drone (loopback for a loopback drone) and connected, so the kernel only delivers the
// drone's datagrams. Errors: proxy_error.hpp.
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

#include "proxy_error.hpp"
#include "tandem/posix/serial_port.hpp"
#include "tandem/proxy/latency_histogram.hpp"
#include "tandem/proxy/proxy_args.hpp"
#include "tandem/proxy/proxy_core.hpp"

namespace {

using tandem::proxy::ProxyArgs;
using tandem::proxy::ProxyConfig;
using tandem::proxy::ProxyCore;
using tandem::proxy::ProxyError;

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

std::string errno_text() {
  return std::strerror(errno);
}

sockaddr_in drone_address(const std::string& ipv4) {
  sockaddr_in drone{};
  drone.sin_family = AF_INET;
  if (::inet_pton(AF_INET, ipv4.c_str(), &drone.sin_addr) != 1)
    throw ProxyError("--drone '" + ipv4 + "' is not a numeric IPv4 address (e.g. 192.168.1.1)");
  return drone;
}

// A UDP socket bound to the local address that routes to `drone` and connected to
// drone:port (connect() on UDP sends nothing).
int connected_udp(const sockaddr_in& drone, uint16_t port) {
  const std::string peer_name = std::string(inet_ntoa(drone.sin_addr)) + ":" + std::to_string(port);
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw ProxyError("UDP socket for " + peer_name + ": " + errno_text());
  sockaddr_in peer = drone;
  peer.sin_port = htons(port);
  // Find the local address with a throw-away connect, then bind to it explicitly.
  const int probe = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in local{};
  socklen_t len = sizeof local;
  if (probe < 0 || ::connect(probe, reinterpret_cast<const sockaddr*>(&peer), sizeof peer) != 0 ||
      ::getsockname(probe, reinterpret_cast<sockaddr*>(&local), &len) != 0)
    throw ProxyError("no route to the drone at " + peer_name + ": " + errno_text() +
                     " (is the drone's Wi-Fi up? check --drone)");
  ::close(probe);
  local.sin_port = 0;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0)
    throw ProxyError("UDP socket for " + peer_name + ": bind: " + errno_text());
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&peer), sizeof peer) != 0)
    throw ProxyError("UDP socket for " + peer_name + ": connect: " + errno_text());
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  return fd;
}

// The whole config file. fopen() opens a directory and fread() then returns nothing,
// which would read as an empty config: only a regular file of sane size is taken.
std::string read_config_file(const std::string& path) {
  constexpr off_t kMaxConfigBytes = 1 << 20;
  const std::string what = "cannot read config " + path + ": ";
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw ProxyError(what + errno_text() + " (--config FILE)");
  struct stat st {};
  if (::fstat(::fileno(f), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size > kMaxConfigBytes) {
    const bool big = st.st_size > kMaxConfigBytes;
    std::fclose(f);
    throw ProxyError(what + (big ? "larger than 1 MiB" : "not a regular file"));
  }
  std::string s;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0 && s.size() <= size_t(kMaxConfigBytes))
    s.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw ProxyError(what + "read error");
  return s;
}

ProxyConfig load_config(const ProxyArgs& args) {
  ProxyConfig config;
  if (!args.config_file.empty()) {
    const auto errors =
        tandem::proxy::parse_config_text(config, read_config_file(args.config_file));
    std::string lines;
    for (const auto& e : errors)
      lines += (lines.empty() ? "" : "\n") + args.config_file + ": " + e;
    if (!lines.empty()) throw ProxyError(lines);
  }
  if (args.rate_given) config.rate_hz = args.rate_hz;
  if (args.verbose) config.verbose = true;
  const std::string invalid = tandem::proxy::validate(config);
  if (!invalid.empty()) throw ProxyError("bad configuration: " + invalid);
  return config;
}

// -1 and *error when it cannot be opened (at start that is fatal, later it is retried).
int open_serial(const ProxyArgs& args, std::string* error) {
  const int fd = tandem::posix::open_serial(args.serial, args.baud, error);
  if (fd < 0)
    *error += " (--serial: the drone's debug port, /dev/ttyO3 on a 2.0, /dev/ttyPA0 on a 1.0)";
  return fd;
}

std::string stats_line(ProxyCore& core, const tandem::proxy::LatencyHistogram& latency) {
  const auto& ns = core.navdata().stats();
  const auto& ps = core.stats();
  return "navdata " + std::to_string(ns.accepted) + " ok, " + std::to_string(ns.rejected) +
         " rejected, " + std::to_string(ns.stale) + " stale, " + std::to_string(ns.handshakes) +
         " handshakes; NavState " + std::to_string(ps.navstate_queued) + " queued, " +
         std::to_string(ps.navstate_decimated) + " decimated, " +
         std::to_string(core.serial_out().dropped()) + " dropped (serial busy); relay " +
         std::to_string(latency.count()) + " frames p50 " +
         std::to_string(latency.quantile_us(0.5)) + " us p99 " +
         std::to_string(latency.quantile_us(0.99)) + " us max " + std::to_string(latency.max_us()) +
         " us; Command " + std::to_string(ps.commands_ok) + " ok, " +
         std::to_string(core.serial_in().errors()) + " bad frames; AT " +
         std::to_string(ps.at_datagrams) + " datagrams";
}

// The poll loop: the core's outputs go to the sockets and the port, their inputs to
// the core. Owns the three descriptors.
class Relay {
 public:
  Relay(const ProxyArgs& args, const ProxyConfig& config, int serial, int nav, int at)
      : args_(args),
        verbose_(config.verbose),
        core_(config, monotonic_us()),
        serial_(serial),
        nav_(nav),
        at_(at) {}
  ~Relay() {
    for (int fd : {serial_, nav_, at_})
      if (fd >= 0) ::close(fd);
  }
  Relay(const Relay&) = delete;
  Relay& operator=(const Relay&) = delete;

  void run() {
    next_stats_us_ = monotonic_us() + 10000000ull;
    while (!g_stop) {
      const uint64_t now = monotonic_us();
      core_.tick(now);
      send_datagrams();
      const bool want_out = write_serial();
      for (const auto& line : core_.take_log())
        log_line(line);
      if (verbose_ && now >= next_stats_us_) {
        log_line("stats: " + stats_line(core_, latency_));
        next_stats_us_ = now + 10000000ull;
      }
      wait_and_read(want_out);
    }
    log_line("stopping: " + stats_line(core_, latency_));
  }

 private:
  void send_datagrams();
  bool write_serial();  // true: the port did not take everything
  void wait_and_read(bool want_out);
  void read_serial(uint64_t now, short revents);

  const ProxyArgs& args_;
  const bool verbose_;
  ProxyCore core_;
  int serial_, nav_, at_;
  // Datagram received -> NavState frame written, per frame (reported in the statistics).
  tandem::proxy::LatencyHistogram latency_;
  uint64_t serial_retry_us_ = 0, next_stats_us_ = 0;
  bool at_error_logged_ = false;
  uint8_t buf_[4096];
};

void Relay::send_datagrams() {
  if (core_.take_wake_request()) {
    if (::send(nav_, tandem::proxy::NavdataClient::kWakeDatagram, 4, 0) < 0 && verbose_)
      log_line("navdata wake-up: " + errno_text());
  }
  std::string datagram;
  while (core_.take_at_datagram(&datagram)) {
    if (::send(at_, datagram.data(), datagram.size(), 0) < 0) {
      if (!at_error_logged_) log_line("AT send: " + errno_text());
      at_error_logged_ = true;
    } else {
      at_error_logged_ = false;
    }
  }
}

// Serial output: write what the port takes now, never wait for it.
bool Relay::write_serial() {
  if (serial_ < 0) return false;
  size_t n = 0;
  while (const uint8_t* p = core_.serial_out().peek(&n)) {
    const ssize_t w = ::write(serial_, p, n);
    if (w <= 0) return true;
    uint64_t rx_us = 0;
    if (core_.serial_out().consume(static_cast<size_t>(w), &rx_us))
      latency_.add(monotonic_us() - rx_us);
  }
  return false;
}

void Relay::wait_and_read(bool want_out) {
  pollfd fds[3] = {{nav_, POLLIN, 0}, {at_, POLLIN, 0}, {serial_, POLLIN, 0}};
  if (want_out) fds[2].events |= POLLOUT;
  const int nfds = serial_ >= 0 ? 3 : 2;
  uint64_t now = monotonic_us();
  uint64_t deadline = core_.next_deadline_us();
  if (serial_ < 0) deadline = std::min(deadline, serial_retry_us_);
  const int timeout_ms =
      deadline <= now ? 0
                      : static_cast<int>(std::min<uint64_t>((deadline - now + 999) / 1000, 1000));
  if (::poll(fds, static_cast<nfds_t>(nfds), timeout_ms) < 0 && errno != EINTR)
    throw ProxyError("poll: " + errno_text());
  now = monotonic_us();
  if (fds[0].revents & (POLLIN | POLLERR)) {
    // One datagram per wake-up: a further one makes poll() return at once, and the
    // common case (one pending) saves the recv() that would only say EAGAIN.
    // ECONNREFUSED is an ICMP port unreachable: the drone is not (yet) there.
    const ssize_t n = ::recv(nav_, buf_, sizeof buf_, 0);
    if (n > 0) core_.on_navdata_datagram(now, buf_, static_cast<size_t>(n));
  }
  if (fds[1].revents & (POLLIN | POLLERR)) {
    // Nothing is expected on the AT socket; drain datagrams and pending ICMP errors.
    while (::recv(at_, buf_, sizeof buf_, 0) >= 0 || errno == ECONNREFUSED) {
    }
  }
  read_serial(now, serial_ >= 0 ? fds[2].revents : 0);
}

void Relay::read_serial(uint64_t now, short revents) {
  if (serial_ >= 0 && (revents & POLLIN)) {
    ssize_t n;
    while ((n = ::read(serial_, buf_, sizeof buf_)) > 0)
      core_.on_serial_bytes(now, buf_, static_cast<size_t>(n));
  }
  if (serial_ >= 0 && (revents & (POLLHUP | POLLERR | POLLNVAL)) && !(revents & POLLIN)) {
    // The other end went away (pty master closed, adapter unplugged): reopen later.
    log_line("serial " + args_.serial + " hung up; retrying every 500 ms");
    ::close(serial_);
    serial_ = -1;
    serial_retry_us_ = now + 500000;
  }
  if (serial_ < 0 && now >= serial_retry_us_) {
    std::string error;
    serial_ = open_serial(args_, &error);
    if (serial_ >= 0) log_line("serial " + args_.serial + " reopened");
    serial_retry_us_ = now + 500000;
  }
}

int run(int argc, char** argv) {
  ProxyArgs args;
  const std::string err = tandem::proxy::parse_proxy_args(argc, argv, &args);
  if (!err.empty()) {
    std::fprintf(stderr, "drone-proxy: %s\n\n%s", err.c_str(), tandem::proxy::kProxyUsage);
    return tandem::proxy::kProxyErrorExit;
  }
  if (args.help) {
    std::fputs(tandem::proxy::kProxyUsage, stdout);
    return 0;
  }
  const ProxyConfig config = load_config(args);
  const sockaddr_in drone = drone_address(args.drone);
  std::string serial_error;
  const int serial = open_serial(args, &serial_error);
  if (serial < 0) throw ProxyError(serial_error);
  Relay relay(args, config, serial, connected_udp(drone, args.navdata_port),
              connected_udp(drone, args.at_port));

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);
  log_line("serial " + args.serial + " at " + std::to_string(args.baud) + " baud, drone " +
           args.drone + " navdata " + std::to_string(args.navdata_port) + " AT " +
           std::to_string(args.at_port) + ", NavState at most " +
           (config.rate_hz > 0 ? std::to_string(static_cast<int>(config.rate_hz)) + " Hz"
                               : std::string("every packet")));
  relay.run();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  g_start_us = monotonic_us();
  try {
    return run(argc, argv);
  } catch (const ProxyError& e) {
    const std::string lines = e.what();
    for (size_t at = 0; at <= lines.size();) {
      size_t nl = lines.find('\n', at);
      if (nl == std::string::npos) nl = lines.size();
      std::fprintf(stderr, "drone-proxy: %s\n", lines.substr(at, nl - at).c_str());
      at = nl + 1;
    }
    return tandem::proxy::kProxyErrorExit;
  }
}
