// follower: the follower's program on its ARM board (docs/follower.md). One poll loop on
// the monotonic clock around the pure core (tandem::follower::Follower): camera frames
// in, NavState/Heartbeat from the drone-proxy over the serial port, Commands out after
// every frame and at 50 Hz between frames, operator input on stdin, SIGINT/SIGTERM =
// land then exit (also after any landing once stdin is closed, or with
// --exit-after-landing), one CSV row per frame, capture -> Command latency statistics.
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tandem/camera/camera_model.hpp"
#include "tandem/follower/follower.hpp"
#include "tandem/follower/follower_config.hpp"
#include "tandem/follower/runtime/camera_uri.hpp"
#include "tandem/follower/runtime/csv_log.hpp"
#include "tandem/follower/runtime/follower_args.hpp"
#include "tandem/follower/runtime/latency_stats.hpp"
#include "tandem/follower/runtime/serial_link.hpp"
#include "tandem/geometry/marker_pattern.hpp"

namespace {

using namespace tandem;
using namespace tandem::follower;
using namespace tandem::follower::runtime;

constexpr uint64_t kCommandPeriodUs = 20000;    // >= 50 Hz between frames
constexpr uint64_t kSerialRetryUs = 500000;     // reopen a vanished port every 0.5 s
constexpr uint64_t kSerialGiveUpUs = 10000000;  // then give up: the proxy has landed
constexpr uint64_t kStatsPeriodUs = 10000000;

volatile std::sig_atomic_t g_signals = 0;
void on_signal(int) {
  g_signals = g_signals + 1;
}

uint64_t monotonic_us() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return uint64_t(ts.tv_sec) * 1000000u + uint64_t(ts.tv_nsec) / 1000u;
}

uint64_t g_start_us = 0;
void log_line(const std::string& s) {
  std::fprintf(stderr, "follower: [%8.3f] %s\n", double(monotonic_us() - g_start_us) / 1e6,
               s.c_str());
}

[[noreturn]] void config_error(const std::string& s) {
  std::fprintf(stderr, "follower: %s\n", s.c_str());
  std::exit(2);
}

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) config_error("cannot read " + what + " " + path + ": " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

FollowerConfig load_config(const FollowerArgs& a) {
  try {
    FollowerConfig c;
    if (!a.camera_info.empty())
      c.pipeline.camera =
          camera::parse_camera_info_yaml(read_text(a.camera_info, "camera info"), a.camera_info);
    if (!a.pattern.empty())
      c.pipeline.pattern = geometry::parse_pattern_yaml(read_text(a.pattern, "pattern"), a.pattern);
    if (!a.mount.empty())
      c.pipeline.mount = geometry::parse_mount_yaml(read_text(a.mount, "mount"), a.mount);
    apply_follower_yaml(read_text(a.config, "config"), a.config, &c);
    return c;
  } catch (const std::exception& e) {
    config_error(e.what());
  }
}

std::string ms(uint64_t us) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f ms", double(us) / 1000.0);
  return b;
}

class Runtime {
 public:
  Runtime(const FollowerArgs& args, Follower& follower, std::unique_ptr<FrameSource> camera,
          int serial_fd)
      : args_(args),
        follower_(follower),
        camera_(std::move(camera)),
        serial_(std::make_unique<SerialLink>(serial_fd, args.serial)) {}
  bool open_log(std::string* error) { return log_.open(args_.log, csv_header(), error); }
  int run();

 private:
  void on_camera();
  void send_now(uint64_t now);
  void on_serial(short revents);
  void on_stdin();
  void operator_command(OperatorCommand c, const char* why);
  void serial_retry(uint64_t now);
  int poll_timeout_ms(uint64_t now) const;
  std::string stats() const;

  const FollowerArgs& args_;
  Follower& follower_;
  std::unique_ptr<FrameSource> camera_;
  std::unique_ptr<SerialLink> serial_;
  CsvLog log_;
  LatencyStats latency_;
  FollowerState last_state_ = FollowerState::Idle;
  bool camera_open_ = true, stdin_open_ = true, started_ = false, navstate_lost_ = false;
  int handled_signals_ = 0;
  uint64_t next_command_us_ = 0, serial_lost_us_ = 0, next_retry_us_ = 0, next_stats_us_ = 0;
  uint64_t frames_ = 0, commands_ = 0;
  std::string stdin_line_;
};

void Runtime::operator_command(OperatorCommand c, const char* why) {
  log_line(std::string("operator: ") + why);
  if (c == OperatorCommand::Start) started_ = true;
  follower_.on_operator(c, monotonic_us());
}

void Runtime::send_now(uint64_t now) {
  const std::optional<msg::Command> c = follower_.command(now);
  next_command_us_ = now + kCommandPeriodUs;
  if (!c || !serial_) return;
  if (serial_->send(*c)) ++commands_;
}

void Runtime::on_camera() {
  CameraFrame f;
  for (;;) {
    const uint64_t now = monotonic_us();
    const ReadStatus s = camera_->read(now, &f);
    if (s == ReadStatus::NotYet) return;
    if (s != ReadStatus::Frame) {
      camera_open_ = false;
      log_line(s == ReadStatus::Finished
                   ? "camera: stream finished after " + std::to_string(frames_) + " frames"
                   : camera_->error() + "; the follower hovers, then lands (marker-loss failsafe)");
      return;
    }
    ++frames_;
    FrameRecord rec = follower_.on_frame(f.view, f.capture_us, monotonic_us());
    const std::optional<msg::Command> c = follower_.command(monotonic_us());
    rec.command_sent = c && serial_ && serial_->send(*c);
    if (c) rec.command = *c;
    const uint64_t sent_us = monotonic_us();
    next_command_us_ = sent_us + kCommandPeriodUs;
    rec.latency_ms = double(sent_us - f.capture_us) / 1000.0;
    if (rec.command_sent) {
      ++commands_;
      latency_.add(sent_us - f.capture_us);
    }
    append_csv_row(rec, log_.row_buffer());
    log_.row_done();
  }
}

void Runtime::on_serial(short revents) {
  if (!serial_) return;
  const uint64_t now = monotonic_us();
  serial_->read_available(
      [&](const msg::NavState& n) {
        follower_.on_navstate(n, now);
        serial_lost_us_ = 0;  // the link works (again)
      },
      [&](const msg::Heartbeat& h) { follower_.on_heartbeat(h, now); });
  if (!serial_->lost() && (revents & (POLLHUP | POLLERR | POLLNVAL))) serial_->hung_up();
  if (serial_->lost()) {
    if (serial_lost_us_ == 0)
      log_line(serial_->error() + "; the drone-proxy's failsafe hovers and lands the drone " +
               "without Commands; retrying every 0.5 s");
    serial_.reset();
    if (serial_lost_us_ == 0)
      serial_lost_us_ = now;  // a reopened port that fails again
                              // does not restart the clock
    next_retry_us_ = now + kSerialRetryUs;
  }
}

void Runtime::serial_retry(uint64_t now) {
  if (serial_ || now < next_retry_us_) return;
  next_retry_us_ = now + kSerialRetryUs;
  std::string err;
  const int fd = open_serial_port(args_.serial, args_.baud, &err);
  if (fd < 0) return;
  serial_ = std::make_unique<SerialLink>(fd, args_.serial);
  log_line("serial " + args_.serial + " reopened");
}

void Runtime::on_stdin() {
  char buf[256];
  const ssize_t n = ::read(0, buf, sizeof buf);
  if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
    // Operator commands by signal only from now on: nobody can start another flight.
    stdin_open_ = false;
    follower_.finish_after_landing();
    log_line("operator: stdin closed; exiting once the drone is on the ground");
    return;
  }
  for (ssize_t i = 0; i < n; ++i) {
    if (buf[i] != '\n') {
      if (stdin_line_.size() < 200) stdin_line_ += buf[i];
      continue;
    }
    switch (parse_operator_line(stdin_line_)) {
      case OperatorLine::Start:
        operator_command(OperatorCommand::Start, "start");
        break;
      case OperatorLine::Land:
        operator_command(OperatorCommand::Land, "land");
        break;
      case OperatorLine::Quit:
        operator_command(OperatorCommand::Quit, "quit");
        break;
      case OperatorLine::Empty:
        break;
      case OperatorLine::Unknown:
        log_line("operator: unknown command '" + stdin_line_ + "' (start, land, quit)");
        break;
    }
    stdin_line_.clear();
  }
}

int Runtime::poll_timeout_ms(uint64_t now) const {
  uint64_t due = std::min(next_command_us_, now + 100000);
  if (camera_open_) due = std::min(due, camera_->next_due_us());
  if (!serial_) due = std::min(due, next_retry_us_);
  return due <= now ? 0 : int((due - now + 999) / 1000);
}

std::string Runtime::stats() const {
  return std::to_string(frames_) + " frames, " + std::to_string(commands_) + " commands; " +
         "capture->Command latency p50 " + ms(latency_.quantile_us(0.5)) + " p99 " +
         ms(latency_.quantile_us(0.99)) + " max " + ms(latency_.max_us()) + " (" +
         std::to_string(latency_.count()) + " frames); camera skipped " +
         std::to_string(camera_->skipped()) + "; serial errors " +
         std::to_string(serial_ ? serial_->receiver().errors() : 0);
}

int Runtime::run() {
  next_stats_us_ = monotonic_us() + kStatsPeriodUs;
  if (args_.start) operator_command(OperatorCommand::Start, "start (--start)");
  if (args_.exit_after_landing) follower_.finish_after_landing();
  int exit_code = 0;
  while (!follower_.finished()) {
    uint64_t now = monotonic_us();
    if (g_signals > handled_signals_) {
      if (++handled_signals_ >= 2) {
        log_line("second signal: exiting now; the drone-proxy's failsafe lands the drone");
        exit_code = 1;
        break;
      }
      operator_command(OperatorCommand::Quit, "signal: land, then exit");
    }
    if (!started_ && !stdin_open_) {
      log_line("stdin closed before a start: nothing to do (use --start)");
      break;
    }
    if (!started_ && !camera_open_) {
      log_line("camera gone before take-off: nothing to follow");
      exit_code = camera_->error().empty() ? 0 : 1;
      break;
    }
    if (serial_lost_us_ != 0 && now - serial_lost_us_ > kSerialGiveUpUs) {
      log_line("serial " + args_.serial + " lost for 10 s: giving up (the proxy has landed)");
      exit_code = 1;
      break;
    }
    serial_retry(now);
    if (now >= next_command_us_) send_now(now);
    if (follower_.supervisor().navstate_lost() != navstate_lost_) {
      navstate_lost_ = !navstate_lost_;
      const SupervisorConfig& sc = follower_.supervisor().config();
      // The hold ends with NavState back, or in Land (NavStateStale, logged as a state change).
      if (navstate_lost_)
        log_line("NavState lost for " + std::to_string(int(sc.navstate_timeout_ms)) +
                 " ms: hovering; landing after " + std::to_string(int(sc.navstate_land_ms)) +
                 " ms without it");
      else if (follower_.supervisor().reason() != StateReason::NavStateStale)
        log_line(std::string("NavState back: ") + to_string(follower_.state()));
    }
    if (follower_.state() != last_state_) {
      log_line(std::string("state ") + to_string(last_state_) + " -> " +
               to_string(follower_.state()) + " (" + to_string(follower_.supervisor().reason()) +
               ")");
      last_state_ = follower_.state();
    }
    if (args_.verbose && now >= next_stats_us_) {
      log_line("stats: " + stats());
      next_stats_us_ = now + kStatsPeriodUs;
    }
    pollfd fds[3] = {{serial_ ? serial_->fd() : -1, POLLIN, 0},
                     {camera_open_ ? camera_->poll_fd() : -1, POLLIN, 0},
                     {stdin_open_ ? 0 : -1, POLLIN, 0}};
    if (::poll(fds, 3, poll_timeout_ms(monotonic_us())) < 0 && errno != EINTR) {
      log_line(std::string("poll: ") + std::strerror(errno));
      exit_code = 1;
      break;
    }
    if (fds[0].fd >= 0 && fds[0].revents) on_serial(fds[0].revents);
    if (camera_open_) on_camera();
    if (fds[2].fd >= 0 && fds[2].revents) on_stdin();
  }
  if (follower_.finished()) log_line(std::string("finished: ") + to_string(follower_.state()));
  log_line("stopping: " + stats());
  log_.close();
  if (log_.failed()) log_line("warning: the log " + args_.log + " is incomplete (write failed)");
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  g_start_us = monotonic_us();
  FollowerArgs args;
  const std::string err = parse_follower_args(argc, argv, &args);
  if (!err.empty()) {
    std::fprintf(stderr, "follower: %s\n\n%s", err.c_str(), kFollowerUsage);
    return 2;
  }
  if (args.help) {
    std::fputs(kFollowerUsage, stdout);
    return 0;
  }
  CameraUri uri;
  try {
    uri = parse_camera_uri(args.camera);
  } catch (const CameraError& e) {
    config_error(e.what());
  }
  const FollowerConfig config = load_config(args);
  std::unique_ptr<Follower> follower;
  try {
    follower = std::make_unique<Follower>(config);
  } catch (const std::exception& e) {
    config_error(std::string("bad configuration: ") + e.what());
  }
  CameraRequest request;
  request.width = config.pipeline.camera.intrinsics().width;
  request.height = config.pipeline.camera.intrinsics().height;
  std::unique_ptr<FrameSource> camera;
  try {
    camera = open_camera(uri, request, monotonic_us());
  } catch (const CameraError& e) {
    config_error(e.what());
  }
  std::string serr;
  const int serial_fd = open_serial_port(args.serial, args.baud, &serr);
  if (serial_fd < 0) config_error(serr + " (--serial: the drone-proxy's port, e.g. /dev/ttyO3)");
  Runtime rt(args, *follower, std::move(camera), serial_fd);
  if (!rt.open_log(&serr)) config_error(serr);
  ::fcntl(0, F_SETFL, ::fcntl(0, F_GETFL) | O_NONBLOCK);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);
  log_line("camera " + args.camera + "; serial " + args.serial + " at " +
           std::to_string(args.baud) + " baud; log " + args.log);
  return rt.run();
}
