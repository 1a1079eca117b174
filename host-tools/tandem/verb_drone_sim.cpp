// tandem drone-sim: the AR.Drone emulator (host-tools/drone-sim) behind UDP sockets, so
// drone-proxy and ordinary AR.Drone client libraries can fly it. Thin runtime: sockets,
// a poll loop and the monotonic clock scaled by --speed; all behaviour is in
// tandem::sim::DroneEmulator.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "tandem/sim/drone_emulator.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

const char* phase_name(sim::FlightPhase p) {
  switch (p) {
    case sim::FlightPhase::Landed:
      return "landed";
    case sim::FlightPhase::SpinningUp:
      return "spinning-up";
    case sim::FlightPhase::TakingOff:
      return "taking-off";
    case sim::FlightPhase::Flying:
      return "flying";
    case sim::FlightPhase::Landing:
      return "landing";
    case sim::FlightPhase::Emergency:
      return "emergency";
  }
  return "?";
}

int bind_udp(const in_addr& addr, uint16_t port, uint16_t* bound) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) throw Failure(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr = addr;
  a.sin_port = htons(port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    throw Failure("cannot bind UDP port " + std::to_string(port) + ": " + std::strerror(errno), 2);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  *bound = ntohs(a.sin_port);
  return fd;
}

struct Options {
  std::string address = "127.0.0.1";
  int navdata_port = 5554, at_port = 5556;
  uint64_t seed = 1;
  double speed = 1;
  std::string log_path;
  int drone_version = 2;
  double duration_s = 0;
  bool quiet = false;
};

void run(const Options& o) {
  in_addr addr{};
  if (::inet_pton(AF_INET, o.address.c_str(), &addr) != 1)
    throw Failure("--address '" + o.address + "' is not a numeric IPv4 address", 2);
  if (!(o.speed > 0) || o.speed > 100) throw Failure("--speed must be in (0, 100]", 2);
  sim::EmulatorConfig config;
  config.seed = o.seed;
  config.drone_version = o.drone_version;
  sim::DroneEmulator emu(config);

  std::ofstream log;
  if (!o.log_path.empty()) {
    log.open(o.log_path);
    if (!log) throw Failure(o.log_path + ": cannot write", 2);
    log << "t_s,phase,x_m,y_m,altitude_m,vx_m_s,vy_m_s,vz_up_m_s,roll_rad,pitch_rad,yaw_rad,"
           "yaw_rate_rad_s,battery_pct,state_bits\n"
        << std::fixed;
  }
  uint16_t nav_port = 0, at_port = 0;
  const int nav = bind_udp(addr, static_cast<uint16_t>(o.navdata_port), &nav_port);
  const int at = bind_udp(addr, static_cast<uint16_t>(o.at_port), &at_port);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  // The first line is machine-readable: tests start the emulator on port 0 and read it.
  std::cerr << "tandem drone-sim: listening " << o.address << " navdata " << nav_port << " at "
            << at_port << " (AR.Drone " << o.drone_version << ".0, seed " << o.seed << ", speed "
            << o.speed << "x)" << std::endl;

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto sim_now = [&] {
    return std::chrono::duration<double>(clock::now() - start).count() * o.speed;
  };
  sockaddr_in client{};
  bool have_client = false;
  std::vector<std::vector<uint8_t>> out;
  uint8_t buf[65536];
  double next_log = 0;
  sim::FlightPhase phase = emu.model().truth().phase;
  uint32_t com_lost_events = 0;

  auto flush = [&] {
    for (const auto& p : out)
      if (have_client)
        ::sendto(nav, p.data(), p.size(), 0, reinterpret_cast<const sockaddr*>(&client),
                 sizeof client);
    out.clear();
  };

  while (!g_stop) {
    const double now = sim_now();
    if (o.duration_s > 0 && now / o.speed >= o.duration_s) break;
    emu.advance(now, &out);
    flush();
    const auto& s = emu.model().truth();
    if (log.is_open()) {
      while (next_log <= now) {
        log << std::setprecision(3) << emu.time_s() << ',' << phase_name(s.phase) << ','
            << std::setprecision(4) << s.x_m << ',' << s.y_m << ',' << s.altitude_m << ','
            << s.vx_m_s << ',' << s.vy_m_s << ',' << s.vz_up_m_s << ',' << s.roll_rad << ','
            << s.pitch_rad << ',' << s.yaw_rad << ',' << s.yaw_rate_rad_s << ','
            << std::setprecision(2) << emu.model().battery_pct() << ',' << emu.last_state() << '\n';
        next_log += 0.02;
      }
    }
    if (!o.quiet && s.phase != phase) {
      std::cerr << "tandem drone-sim: [" << std::setprecision(3) << std::fixed << now << "] "
                << phase_name(phase) << " -> " << phase_name(s.phase) << std::endl;
      phase = s.phase;
    }
    if (!o.quiet && emu.stats().com_lost_events != com_lost_events) {
      com_lost_events = emu.stats().com_lost_events;
      std::cerr << "tandem drone-sim: [" << now << "] no AT command for 2 s: com lost, landing"
                << std::endl;
    }

    const double next = std::min(emu.next_navdata_s(), now + 0.02 * o.speed);
    const int timeout_ms =
        std::max(0, static_cast<int>(std::ceil((next - sim_now()) / o.speed * 1000)));
    pollfd fds[2] = {{nav, POLLIN, 0}, {at, POLLIN, 0}};
    if (::poll(fds, 2, timeout_ms) < 0 && errno != EINTR)
      throw Failure(std::string("poll: ") + std::strerror(errno));
    if (fds[0].revents & POLLIN) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      ssize_t n;
      while ((n = ::recvfrom(nav, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len)) >=
             0) {
        const double t = sim_now();
        emu.advance(t, &out);
        flush();
        if (!o.quiet && (!have_client || from.sin_port != client.sin_port ||
                         from.sin_addr.s_addr != client.sin_addr.s_addr || !emu.streaming()))
          std::cerr << "tandem drone-sim: [" << std::setprecision(3) << std::fixed << t
                    << "] navdata to " << inet_ntoa(from.sin_addr) << ":" << ntohs(from.sin_port)
                    << std::endl;
        client = from;
        have_client = true;
        emu.on_navdata_request(t, buf, static_cast<size_t>(n));
        len = sizeof from;
      }
    }
    if (fds[1].revents & POLLIN) {
      ssize_t n;
      while ((n = ::recv(at, buf, sizeof buf, 0)) >= 0) {
        const double t = sim_now();
        emu.advance(t, &out);
        flush();
        emu.on_at_datagram(
            t, std::string_view(reinterpret_cast<const char*>(buf), static_cast<size_t>(n)));
      }
    }
  }
  ::close(nav);
  ::close(at);
  const auto& st = emu.stats();
  std::cerr << "tandem drone-sim: stopped after " << std::setprecision(1) << std::fixed
            << emu.time_s() << " s: " << st.commands << " AT commands (" << st.seq_rejected
            << " out of sequence, " << st.malformed << " malformed, " << st.config_ignored
            << " CONFIG without CONFIG_IDS), " << st.navdata_sent << " navdata packets, "
            << st.wakeups << " wake-ups" << std::endl;
}

}  // namespace

void add_drone_sim(CLI::App& app, Context&) {
  auto* verb = app.add_subcommand(
      "drone-sim",
      "AR.Drone emulator on UDP (navdata, AT commands) flying the AR.Drone dynamics model");
  static Options o;
  verb->add_option("--address", o.address, "Numeric IPv4 address to serve on")
      ->capture_default_str();
  verb->add_option("--navdata-port", o.navdata_port, "Navdata port (0: any free port)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  verb->add_option("--at-port", o.at_port, "AT command port (0: any free port)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  verb->add_option("--seed", o.seed, "Random seed of the sensor noise and drift")
      ->capture_default_str();
  verb->add_option("--speed", o.speed, "Simulated seconds per wall-clock second")
      ->capture_default_str();
  verb->add_option("--log", o.log_path, "Write the true state as CSV (every 20 ms simulated)");
  verb->add_option("--drone-version", o.drone_version, "1 or 2 (2: CONFIG_IDS multiconfig rule)")
      ->capture_default_str()
      ->check(CLI::IsMember({1, 2}));
  verb->add_option("--duration", o.duration_s, "Stop after this many wall-clock seconds (0: never)")
      ->capture_default_str();
  verb->add_flag("--quiet", o.quiet, "Only the start and stop lines");
  verb->callback([] { run(o); });
}

}  // namespace tandem::cli
