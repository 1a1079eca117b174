// bench_proxy: drone-proxy relay latency (navdata datagram sent -> NavState frame read
// back from the serial pty), CPU time per packet and peak RSS of the real native binary,
// with this program playing the drone on 127.0.0.1 (UDP) and the controller (pty).
//
//   A  real time: 200 Hz full-navdata packets (the 2120-byte real capture, sequence and
//      checksum rewritten) for 20 s, default settings (forwarded at 100 Hz): latency,
//      CPU per packet and % of one core, peak RSS (getrusage of the child).
//   B  10^5 packets at 2 kHz with --rate 0 (every packet forwarded): the latency figure
//      over the full count. Running 10x faster than the drone is valid for latency
//      because each packet is handled in tens of microseconds, far below the 500 us
//      between packets: nothing queues, as checked by comparing B's p50 with A's.
//   C  the proxy core alone, in simulated time, 10^5 packets: CPU per packet.
//   baseline: the same kernel path without the proxy (UDP recv -> pty write in a thread
//      of this program), measured in the same run.
// The latency is measured end to end with one monotonic clock, so it is an upper bound
// on the proxy's own datagram-received-to-frame-written time.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "tandem/ardrone/navdata_parser.hpp"
#include "tandem/link.hpp"
#include "tandem/proxy/proxy_core.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
double now_us() {
  return std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch()).count();
}

std::vector<uint8_t> g_fixture;

// The real capture with a new sequence number, com-watchdog bit cleared, checksum fixed.
std::vector<uint8_t> packet(uint32_t seq, bool ack) {
  std::vector<uint8_t> p = g_fixture;
  uint32_t state = 0x0F8000D0u & ~(1u << 6);  // 0x4F8000D0 without bit 30
  if (ack) state |= 1u << 6;
  for (int i = 0; i < 4; ++i) {
    p[4 + i] = static_cast<uint8_t>(state >> (8 * i));
    p[8 + i] = static_cast<uint8_t>(seq >> (8 * i));
  }
  const uint32_t cks = tandem::ardrone::navdata_checksum(p.data(), p.size() - 8);
  for (int i = 0; i < 4; ++i)
    p[p.size() - 4 + i] = static_cast<uint8_t>(cks >> (8 * i));
  return p;
}

int udp_socket(uint16_t* port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  *port = ntohs(a.sin_port);
  return fd;
}

struct Stats {
  std::vector<double> v;
  double cpu_s = 0, wall_s = 0;  // the baseline relay thread's CPU time over the run
  double pct(double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
  }
};

struct RunResult {
  Stats latency_us;
  size_t sent = 0, received = 0;
  double cpu_s = 0, wall_s = 0;
  long max_rss_kb = 0;
  std::string proxy_stats;
  double proxy_p50_us = -1, proxy_p99_us = -1;
};

// Runs the proxy binary against a fake drone for `packets` packets at `hz`.
RunResult run_proxy(const std::string& binary, size_t packets, double hz, const char* rate) {
  RunResult r;
  int master, slave;
  char name[128];
  termios t{};
  cfmakeraw(&t);
  if (::openpty(&master, &slave, name, &t, nullptr) != 0) std::exit(1);
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  uint16_t nav_port, at_port;
  const int nav = udp_socket(&nav_port), at = udp_socket(&at_port);
  const std::string np = std::to_string(nav_port), ap = std::to_string(at_port);
  std::vector<std::string> args = {binary,      "--serial",       name, "--drone",
                                   "127.0.0.1", "--navdata-port", np,   "--at-port",
                                   ap,          "--rate",         rate};
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = "/tmp/bench_proxy_" + std::to_string(::getpid()) + ".log";
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (posix_spawn(&pid, binary.c_str(), &fa, nullptr, argv.data(), environ) != 0) std::exit(1);
  posix_spawn_file_actions_destroy(&fa);

  // Wait for the wake-up to learn the proxy's navdata address.
  sockaddr_in proxy{};
  socklen_t plen = sizeof proxy;
  uint8_t buf[4096];
  pollfd pw{nav, POLLIN, 0};
  if (::poll(&pw, 1, 5000) <= 0) {
    std::fprintf(stderr, "bench_proxy: no wake-up from %s\n", binary.c_str());
    std::exit(1);
  }
  ::recvfrom(nav, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&proxy), &plen);

  std::vector<double> sent_at(packets + 1, 0.0);
  tandem::Receiver rx;
  bool ack = false;
  const double period = 1e6 / hz, start = now_us();
  double next = start;
  size_t seq = 0;
  auto drain = [&] {
    ssize_t n;
    while ((n = ::read(master, buf, sizeof buf)) > 0) {
      const double t_rx = now_us();
      for (ssize_t i = 0; i < n; ++i) {
        tandem::msg::NavState s;
        if (rx.push(buf[i]) && rx.decode(s)) {
          // Match by the low 16 bits of the sequence (unique within the window).
          size_t k = seq;
          while (k > 0 && (k & 0xFFFF) != s.navdata_seq)
            --k;
          if (k > 0 && sent_at[k] > 0) {
            r.latency_us.v.push_back(t_rx - sent_at[k]);
            sent_at[k] = 0;
            ++r.received;
          }
        }
      }
    }
    while ((n = ::recv(at, buf, sizeof buf, 0)) > 0) {
      const std::string s(reinterpret_cast<char*>(buf), static_cast<size_t>(n));
      if (s.find("AT*CONFIG=") != std::string::npos) ack = true;
      if (s.find(",5,0\r") != std::string::npos) ack = false;
    }
  };
  while (seq < packets) {
    const double now = now_us();
    if (now >= next) {
      ++seq;
      const auto p = packet(static_cast<uint32_t>(seq), ack);
      sent_at[seq] = now_us();
      ::sendto(nav, p.data(), p.size(), 0, reinterpret_cast<sockaddr*>(&proxy), plen);
      ++r.sent;
      next += period;
    }
    pollfd fds[2] = {{master, POLLIN, 0}, {at, POLLIN, 0}};
    const double wait = next - now_us();
    // Sub-millisecond waits: poll has 1 ms resolution, so spin with a 0 timeout.
    ::poll(fds, 2, wait > 1500 ? static_cast<int>(wait / 1000) - 1 : 0);
    drain();
  }
  const double end = now_us() + 200000;
  while (now_us() < end) {
    pollfd p{master, POLLIN, 0};
    ::poll(&p, 1, 10);
    drain();
  }
  r.wall_s = (now_us() - start) / 1e6;
  ::kill(pid, SIGTERM);
  int status;
  rusage ru{};
  // A proxy that ignores SIGTERM for 5 s is killed (its figures are then incomplete).
  const double give_up = now_us() + 5e6;
  while (::wait4(pid, &status, WNOHANG, &ru) == 0) {
    if (now_us() > give_up) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &ru);
      break;
    }
    ::usleep(10000);
  }
  r.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
  r.max_rss_kb = ru.ru_maxrss;
  // The proxy's own figures: its exit line ("stopping: ... relay N frames p50 .. p99 ..").
  std::ifstream lf(log);
  std::string line;
  while (std::getline(lf, line))
    if (line.find("stopping: ") != std::string::npos)
      r.proxy_stats = line.substr(line.find("stopping: ") + 10);
  ::unlink(log.c_str());
  const auto pos = r.proxy_stats.find(" frames p50 ");
  if (pos != std::string::npos)
    std::sscanf(r.proxy_stats.c_str() + pos, " frames p50 %lf us p99 %lf us", &r.proxy_p50_us,
                &r.proxy_p99_us);
  ::close(master);
  ::close(slave);
  ::close(nav);
  ::close(at);
  return r;
}

// The same kernel path without the proxy: UDP datagram -> thread -> 32-byte pty write.
Stats baseline(size_t packets, double hz) {
  int master, slave;
  termios t{};
  cfmakeraw(&t);
  ::openpty(&master, &slave, nullptr, &t, nullptr);
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  uint16_t port, tx_port;
  const int rx = udp_socket(&port), tx = udp_socket(&tx_port);
  ::fcntl(rx, F_SETFL, 0);
  sockaddr_in dst{};
  dst.sin_family = AF_INET;
  dst.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  dst.sin_port = htons(port);
  std::atomic<bool> stop{false};
  // Like the proxy at its default --rate 100 with 200 Hz input: poll + recv per packet, a
  // pty write for every other one. Its CPU time is the floor for any relay on this kernel.
  double relay_cpu_s = 0;
  std::thread relay([&] {
    uint8_t b[4096], frame[32] = {};
    timespec c0{}, c1{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    unsigned n = 0;
    while (!stop) {
      pollfd p{rx, POLLIN, 0};
      if (::poll(&p, 1, 50) > 0 && ::recv(rx, b, sizeof b, 0) > 0) {
        frame[0] = b[8];
        frame[1] = b[9];
        if (n++ % 2 == 0) (void)!::write(slave, frame, sizeof frame);
      }
    }
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    relay_cpu_s = double(c1.tv_sec - c0.tv_sec) + 1e-9 * double(c1.tv_nsec - c0.tv_nsec);
  });
  Stats s;
  std::vector<double> sent(packets + 1, 0);
  uint8_t buf[4096];
  const double period = 1e6 / hz;
  double next = now_us();
  const double start_us = next;
  size_t seq = 0, got = 0;
  // Every other packet comes back (the relay decimates like the proxy).
  while (got < packets / 2) {
    if (seq < packets && now_us() >= next) {
      ++seq;
      auto p = packet(static_cast<uint32_t>(seq), false);
      sent[seq] = now_us();
      ::sendto(tx, p.data(), p.size(), 0, reinterpret_cast<sockaddr*>(&dst), sizeof dst);
      next += period;
    }
    ssize_t n;
    while ((n = ::read(master, buf, 32)) == 32) {
      const size_t k = static_cast<size_t>(buf[0] | (buf[1] << 8));
      for (size_t j = seq; j > 0; --j)
        if ((j & 0xFFFF) == k && sent[j] > 0) {
          s.v.push_back(now_us() - sent[j]);
          sent[j] = 0;
          ++got;
          break;
        }
    }
    if (seq >= packets && now_us() > next + 1e6) break;
    pollfd p{master, POLLIN, 0};
    const double wait = next - now_us();
    ::poll(&p, 1, wait > 1500 ? static_cast<int>(wait / 1000) - 1 : 0);
  }
  stop = true;
  relay.join();
  s.cpu_s = relay_cpu_s;
  s.wall_s = 1e-6 * (now_us() - start_us);
  ::close(master);
  ::close(slave);
  ::close(rx);
  ::close(tx);
  return s;
}

// The core alone in simulated time: CPU per packet.
double core_cpu_us_per_packet(size_t packets) {
  tandem::proxy::ProxyConfig c;
  tandem::proxy::ProxyCore core(c, 0);
  std::vector<std::vector<uint8_t>> pk;
  for (uint32_t i = 1; i <= 1000; ++i)
    pk.push_back(packet(i, false));
  timespec a{}, b{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
  uint64_t t = 0;
  std::string at;
  for (size_t i = 0; i < packets; ++i) {
    t += 5000;  // 200 Hz
    auto& p = pk[i % pk.size()];
    const uint32_t seq = static_cast<uint32_t>(i + 1);
    for (int k = 0; k < 4; ++k)
      p[8 + k] = static_cast<uint8_t>(seq >> (8 * k));
    const uint32_t cks = tandem::ardrone::navdata_checksum(p.data(), p.size() - 8);
    for (int k = 0; k < 4; ++k)
      p[p.size() - 4 + k] = static_cast<uint8_t>(cks >> (8 * k));
    core.on_navdata_datagram(t, p.data(), p.size());
    core.tick(t);
    while (core.take_at_datagram(&at)) {
    }
    size_t n;
    while (core.serial_out().peek(&n))
      core.serial_out().consume(n, nullptr);
  }
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
  const double s =
      static_cast<double>(b.tv_sec - a.tv_sec) + static_cast<double>(b.tv_nsec - a.tv_nsec) / 1e9;
  return s * 1e6 / static_cast<double>(packets);
}

}  // namespace

int main(int argc, char** argv) {
  // bench_proxy [BINARY] [--quick]: --quick runs the baseline and A only.
  std::string binary = TANDEM_PROXY_BIN;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else {
      binary = argv[i];
    }
  }
  std::ifstream in(TANDEM_FIXTURE, std::ios::binary);
  g_fixture.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (g_fixture.size() != 2120) {
    std::fprintf(stderr, "bench_proxy: cannot read %s\n", TANDEM_FIXTURE);
    return 1;
  }
  std::printf("bench_proxy: %s\n", binary.c_str());
  std::printf("input: the real 2120-byte full-navdata capture, sequence/checksum rewritten\n\n");

  Stats base = baseline(4000, 200);
  const double base_p50 = base.pct(0.5), base_p99 = base.pct(0.99);
  std::printf(
      "baseline (UDP -> thread -> pty, no proxy, every other packet written), 4000 @ 200 Hz: "
      "p50 %.1f us, p99 %.1f us\n"
      "   baseline CPU %.3f %% of one core, %.1f us per packet (the kernel path alone)\n",
      base_p50, base_p99, 100 * base.cpu_s / base.wall_s, 1e6 * base.cpu_s / 4000.0);

  RunResult a = run_proxy(binary, 4000, 200, "100");
  const double a50 = a.latency_us.pct(0.5), a99 = a.latency_us.pct(0.99);
  std::printf("A  real time, 4000 packets @ 200 Hz, --rate 100: %zu NavState (decimated %zu)\n",
              a.received, a.sent - a.received);
  std::printf("   end to end p50 %.1f us (%.2fx baseline), p99 %.1f us (%.2fx), max %.1f us\n", a50,
              a50 / base_p50, a99, a99 / base_p99, a.latency_us.pct(1.0));
  std::printf("   in the proxy (datagram received -> frame written): p50 %.0f us, p99 %.0f us\n",
              a.proxy_p50_us, a.proxy_p99_us);
  std::printf("   proxy: %s\n", a.proxy_stats.c_str());
  std::printf("   CPU %.3f s in %.1f s: %.3f %% of one core, %.1f us per packet (%.2fx baseline)\n",
              a.cpu_s, a.wall_s, 100 * a.cpu_s / a.wall_s,
              1e6 * a.cpu_s / static_cast<double>(a.sent),
              (a.cpu_s / a.wall_s) / (base.cpu_s / base.wall_s));
  std::printf("   peak RSS %ld KiB (%.2f MiB)\n", a.max_rss_kb,
              static_cast<double>(a.max_rss_kb) / 1024);

  if (quick) return 0;
  RunResult b = run_proxy(binary, 100000, 2000, "0");
  const double b50 = b.latency_us.pct(0.5), b99 = b.latency_us.pct(0.99);
  std::printf("B  100000 packets @ 2 kHz, --rate 0: %zu NavState of %zu\n", b.received, b.sent);
  std::printf("   end to end p50 %.1f us, p99 %.1f us, p99.9 %.1f us, max %.1f us\n", b50, b99,
              b.latency_us.pct(0.999), b.latency_us.pct(1.0));
  std::printf("   in the proxy: p50 %.0f us, p99 %.0f us\n", b.proxy_p50_us, b.proxy_p99_us);
  std::printf("   proxy: %s\n", b.proxy_stats.c_str());
  std::printf("   CPU %.1f us per packet; peak RSS %ld KiB\n",
              1e6 * b.cpu_s / static_cast<double>(b.sent), b.max_rss_kb);

  const double core_us = core_cpu_us_per_packet(100000);
  std::printf(
      "C  core only, 100000 packets in simulated time: %.2f us CPU per packet "
      "(%.3f %% of one core at 200 Hz)\n",
      core_us, core_us * 200 / 1e4);

  const bool lat = a.proxy_p99_us >= 0 && a.proxy_p99_us <= 1000 && b.proxy_p99_us <= 1000;
  const bool cpu = 100 * a.cpu_s / a.wall_s <= 1.0, rss = a.max_rss_kb <= 4096;
  std::printf(
      "\ngoals: relay p99 <= 1 ms in the proxy: %s; end to end incl. kernel UDP+pty: %s "
      "(baseline p99 %.0f us); <= 1 %% of a core at 200 Hz: %s; RSS <= 4 MiB: %s\n",
      lat ? "met" : "NOT met", a99 <= 1000 && b99 <= 1000 ? "met" : "NOT met", base_p99,
      cpu ? "met" : "NOT met", rss ? "met" : "NOT met");
  return 0;
}
