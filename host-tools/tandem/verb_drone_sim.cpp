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
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "tandem/sim/drone_emulator.hpp"
#include "tandem/sim/truth_wire.hpp"
#include "tandem/sim/vehicles.hpp"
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

// No SO_REUSEADDR: on Linux it lets a second UDP socket bind the same port, so a second
// emulator would silently share the ports (each getting part of the datagrams).
int bind_udp(const in_addr& addr, uint16_t port, const char* option, uint16_t* bound) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) throw Failure(std::string("socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr = addr;
  a.sin_port = htons(port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    ::close(fd);
    const std::string where = "UDP port " + std::to_string(port) + " (" + option + ")";
    if (e == EADDRINUSE)
      throw Failure(where + " is already in use (another tandem drone-sim?): stop it or choose " +
                        option + " (0: any free port)",
                    Exit::Usage);
    throw Failure("cannot bind " + where + ": " + std::strerror(e), Exit::Usage);
  }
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
  std::string truth_udp;  // ADDR:PORT of the truth side channel (tandem sitl's scene)
  // Wind: tandem sim's Gauss-Markov gusts (the same class and seed), in a world frame
  // whose x axis is at -gust_yaw_deg in the model's frame (the drone's start yaw).
  double gust_sd_m_s = 0, gust_tau_s = 2, gust_yaw_deg = 0;
  uint64_t gust_seed = 1;
};

constexpr double kGustStepS = 0.001;  // tandem sim's longest loop step

// The emulator behind its two sockets, stepped by the scaled monotonic clock.
class Server {
 public:
  Server(const Options& o, const in_addr& addr)
      : o_(o), emu_(config(o)), gusts_(o.gust_sd_m_s, o.gust_tau_s, o.gust_seed) {
    open_log();
    open_truth();
    uint16_t nav_port = 0, at_port = 0;
    nav_ = bind_udp(addr, static_cast<uint16_t>(o.navdata_port), "--navdata-port", &nav_port);
    try {
      at_ = bind_udp(addr, static_cast<uint16_t>(o.at_port), "--at-port", &at_port);
    } catch (...) {
      ::close(nav_);
      throw;
    }
    phase_ = emu_.model().truth().phase;
    // The first line is machine-readable: tests start the emulator on port 0 and read it.
    std::cerr << "tandem drone-sim: listening " << o.address << " navdata " << nav_port << " at "
              << at_port << " (AR.Drone " << o.drone_version << ".0, seed " << o.seed << ", speed "
              << o.speed << "x, gusts " << o.gust_sd_m_s << " m/s, t0 monotonic_us "
              << monotonic_us(start_) << ")" << std::endl;
  }
  ~Server() {
    ::close(nav_);
    ::close(at_);
    if (truth_ >= 0) ::close(truth_);
  }
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  void serve() {
    while (!g_stop) {
      const double now = sim_now();
      if (o_.duration_s > 0 && now / o_.speed >= o_.duration_s) break;
      advance(now);
      log_state(now);
      send_truth(now);
      report_events(now);
      double next = std::min(emu_.next_navdata_s(), now + 0.02 * o_.speed);
      if (truth_ >= 0) next = std::min(next, next_truth_);
      const int timeout_ms =
          std::max(0, static_cast<int>(std::ceil((next - sim_now()) / o_.speed * 1000)));
      pollfd fds[2] = {{nav_, POLLIN, 0}, {at_, POLLIN, 0}};
      if (::poll(fds, 2, timeout_ms) < 0 && errno != EINTR)
        throw Failure(std::string("poll: ") + std::strerror(errno));
      if (fds[0].revents & POLLIN) receive_navdata_requests();
      if (fds[1].revents & POLLIN) receive_at_commands();
    }
  }

  void report_stats() const {
    const auto& st = emu_.stats();
    std::cerr << "tandem drone-sim: stopped after " << std::setprecision(1) << std::fixed
              << emu_.time_s() << " s: " << st.commands << " AT commands (" << st.seq_rejected
              << " out of sequence, " << st.malformed << " malformed, " << st.config_ignored
              << " CONFIG without CONFIG_IDS), " << st.flat_trims << " flat trims, "
              << st.navdata_sent << " navdata packets, " << st.wakeups << " wake-ups" << std::endl;
  }

 private:
  using Clock = std::chrono::steady_clock;

  static sim::EmulatorConfig config(const Options& o) {
    sim::EmulatorConfig c;
    c.seed = o.seed;
    c.drone_version = o.drone_version;
    return c;
  }

  // The emulator's time zero (its CSV's t_s = 0) on CLOCK_MONOTONIC, which steady_clock is
  // on Linux: a client started around it (a test, SITL) joins its times with its own.
  static long long monotonic_us(Clock::time_point t) {
    return std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count();
  }

  double sim_now() const {
    return std::chrono::duration<double>(Clock::now() - start_).count() * o_.speed;
  }

  void open_log() {
    if (o_.log_path.empty()) return;
    log_.open(o_.log_path);
    if (!log_) throw Failure(o_.log_path + ": cannot write", Exit::Usage);
    log_ << "t_s,phase,x_m,y_m,altitude_m,vx_m_s,vy_m_s,vz_up_m_s,roll_rad,pitch_rad,yaw_rad,"
            "yaw_rate_rad_s,battery_pct,state_bits\n"
         << std::fixed;
  }

  // The truth side channel: a connected UDP socket to --truth-udp ADDR:PORT.
  void open_truth() {
    if (o_.truth_udp.empty()) return;
    const size_t colon = o_.truth_udp.rfind(':');
    sockaddr_in a{};
    a.sin_family = AF_INET;
    char* end = nullptr;
    const unsigned long port =
        colon == std::string::npos ? 0 : std::strtoul(o_.truth_udp.c_str() + colon + 1, &end, 10);
    if (colon == std::string::npos || *end != '\0' || port == 0 || port > 65535 ||
        ::inet_pton(AF_INET, o_.truth_udp.substr(0, colon).c_str(), &a.sin_addr) != 1)
      throw Failure("--truth-udp '" + o_.truth_udp + "': expected ADDR:PORT (e.g. 127.0.0.1:7000)",
                    Exit::Usage);
    a.sin_port = htons(uint16_t(port));
    truth_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (truth_ < 0 || ::connect(truth_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
      throw Failure("--truth-udp " + o_.truth_udp + ": " + std::strerror(errno));
  }

  // One truth datagram every 5 ms simulated (a lost one is replaced by the next).
  void send_truth(double now) {
    if (truth_ < 0 || now < next_truth_) return;
    sim::TruthSample s;
    s.t_s = emu_.time_s();
    s.state = emu_.model().truth();
    s.sequence = truth_sequence_++;
    uint8_t buf[sim::kTruthDatagramBytes];
    sim::encode_truth(s, buf);
    (void)!::send(truth_, buf, sizeof buf, 0);  // nobody listening yet: ECONNREFUSED, ignored
    next_truth_ = now + 0.005;
  }

  // The gusts on a fixed 1 ms grid up to `t`, rotated into the model's frame.
  void step_wind(double t) {
    if (o_.gust_sd_m_s <= 0) return;
    while (gust_t_ + kGustStepS <= t) {
      gusts_.step(kGustStepS);
      gust_t_ += kGustStepS;
    }
    const double yaw = o_.gust_yaw_deg * M_PI / 180, c = std::cos(yaw), s = std::sin(yaw);
    emu_.model().set_wind(c * gusts_.x() + s * gusts_.y(), -s * gusts_.x() + c * gusts_.y());
  }

  // Runs the emulator up to `t` and sends the navdata it produced to the client.
  void advance(double t) {
    step_wind(t);
    emu_.advance(t, &out_);
    for (const auto& p : out_)
      if (have_client_)
        ::sendto(nav_, p.data(), p.size(), 0, reinterpret_cast<const sockaddr*>(&client_),
                 sizeof client_);
    out_.clear();
  }

  // One CSV row per 20 ms of simulated time.
  void log_state(double now) {
    if (!log_.is_open()) return;
    const auto& s = emu_.model().truth();
    while (next_log_ <= now) {
      log_ << std::setprecision(3) << emu_.time_s() << ',' << phase_name(s.phase) << ','
           << std::setprecision(4) << s.x_m << ',' << s.y_m << ',' << s.altitude_m << ','
           << s.vx_m_s << ',' << s.vy_m_s << ',' << s.vz_up_m_s << ',' << s.roll_rad << ','
           << s.pitch_rad << ',' << s.yaw_rad << ',' << s.yaw_rate_rad_s << ','
           << std::setprecision(2) << emu_.model().battery_pct() << ',' << emu_.last_state()
           << '\n';
      next_log_ += 0.02;
    }
  }

  // Flight-phase changes and command-link losses, on stderr unless --quiet.
  void report_events(double now) {
    if (o_.quiet) return;
    const auto& s = emu_.model().truth();
    if (s.phase != phase_) {
      std::cerr << "tandem drone-sim: [" << std::setprecision(3) << std::fixed << now << "] "
                << phase_name(phase_) << " -> " << phase_name(s.phase) << std::endl;
      phase_ = s.phase;
      trim_reported_ = false;
    }
    // One line per stay on the ground (a client may repeat AT*FTRIM; the count is at the end).
    if (emu_.stats().flat_trims != flat_trims_ && !trim_reported_) {
      trim_reported_ = true;
      std::cerr << "tandem drone-sim: [" << std::setprecision(3) << std::fixed << now
                << "] flat trim (AT*FTRIM on the ground)" << std::endl;
    }
    flat_trims_ = emu_.stats().flat_trims;
    if (emu_.stats().com_lost_events != com_lost_events_) {
      com_lost_events_ = emu_.stats().com_lost_events;
      std::cerr << "tandem drone-sim: [" << now << "] no AT command for 2 s: com lost, landing"
                << std::endl;
    }
  }

  // Navdata port: whoever writes to it becomes the client.
  void receive_navdata_requests() {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    ssize_t n;
    while ((n = ::recvfrom(nav_, buf_, sizeof buf_, 0, reinterpret_cast<sockaddr*>(&from), &len)) >=
           0) {
      const double t = sim_now();
      advance(t);
      if (!o_.quiet && (!have_client_ || from.sin_port != client_.sin_port ||
                        from.sin_addr.s_addr != client_.sin_addr.s_addr || !emu_.streaming()))
        std::cerr << "tandem drone-sim: [" << std::setprecision(3) << std::fixed << t
                  << "] navdata to " << inet_ntoa(from.sin_addr) << ":" << ntohs(from.sin_port)
                  << std::endl;
      client_ = from;
      have_client_ = true;
      emu_.on_navdata_request(t, buf_, static_cast<size_t>(n));
      len = sizeof from;
    }
  }

  void receive_at_commands() {
    ssize_t n;
    while ((n = ::recv(at_, buf_, sizeof buf_, 0)) >= 0) {
      const double t = sim_now();
      advance(t);
      emu_.on_at_datagram(
          t, std::string_view(reinterpret_cast<const char*>(buf_), static_cast<size_t>(n)));
    }
  }

  const Options& o_;
  sim::DroneEmulator emu_;
  sim::detail::Gusts gusts_;
  double gust_t_ = 0;
  std::ofstream log_;
  int nav_ = -1, at_ = -1, truth_ = -1;
  double next_truth_ = 0;
  uint32_t truth_sequence_ = 0;
  const Clock::time_point start_ = Clock::now();
  sockaddr_in client_{};
  bool have_client_ = false;
  std::vector<std::vector<uint8_t>> out_;
  uint8_t buf_[65536];
  double next_log_ = 0;
  sim::FlightPhase phase_;
  uint32_t com_lost_events_ = 0;
  uint32_t flat_trims_ = 0;
  bool trim_reported_ = false;
};

void run(const Options& o) {
  in_addr addr{};
  if (::inet_pton(AF_INET, o.address.c_str(), &addr) != 1)
    throw Failure("--address '" + o.address + "' is not a numeric IPv4 address", Exit::Usage);
  if (!(o.speed > 0) || o.speed > 100) throw Failure("--speed must be in (0, 100]", Exit::Usage);
  Server server(o, addr);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  server.serve();
  server.report_stats();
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
  verb->add_option("--truth-udp", o.truth_udp,
                   "Also send the true state every 5 ms as UDP datagrams to ADDR:PORT "
                   "(tandem/sim/truth_wire.hpp; for tandem sitl)");
  verb->add_option(
          "--gusts", o.gust_sd_m_s,
          "Gauss-Markov wind, standard deviation per axis in m/s (tandem sim's gusts.sd_m_s; "
          "0: no wind)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 5.0));
  verb->add_option("--gusts-tau", o.gust_tau_s, "Wind correlation time in s (gusts.tau_s)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 60.0));
  verb->add_option("--gusts-seed", o.gust_seed,
                   "Seed of the wind (tandem sim's scenario seed: both drones feel the same wind)")
      ->capture_default_str();
  verb->add_option("--gusts-yaw-deg", o.gust_yaw_deg,
                   "The drone's start yaw in the wind's frame (tandem sim: follower.start_yaw_deg)")
      ->capture_default_str();
  verb->callback([] { run(o); });
}

}  // namespace tandem::cli
