// End to end with real processes: `tandem drone-sim` (UDP on 127.0.0.1) + the real
// drone-proxy on one pty + the follower program on another, this test relaying the serial
// bytes between the two pty masters (and decoding them on the way). The follower replays
// frames of a leader moving sideways, rendered here by the one renderer. The follower
// binary is the native build, or what TANDEM_FOLLOWER_CMD names (the armhf build under
// qemu-arm -cpu cortex-a8 for arm:...). Real time: deadlines on conditions.
#include <poll.h>
#include <pty.h>
#include <sys/stat.h>
#include <termios.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/process.hpp"
#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/imageio/image_files.hpp"
#include "tandem/link.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scene.hpp"
#include "tandem/sitl/metrics.hpp"
#include "tandem/test/pty.hpp"

using namespace tandem;
using test::Process;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kRateHz = 20;     // replay rate: frames every 50 ms
constexpr int kHoldFrames = 220;   // 11 s of a still leader: take-off and acquisition
constexpr int kMoveFrames = 30;    // 1.5 s moving right at 0.3 m/s
constexpr int kSettleFrames = 12;  // 0.6 s still, 0.45 m to the right
constexpr int kLossFrames = 170;   // 8.5 s without the balls
constexpr double kLeaderSpeed_m_s = 0.3;

std::vector<std::string> follower_command() {
  return test::command_words("TANDEM_FOLLOWER_CMD", TANDEM_FOLLOWER_BIN);
}

uint64_t steady_us(Clock::time_point t) {
  return uint64_t(
      std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count());
}

using test::Pty;

// Relays bytes between the follower's pty and the proxy's, decoding both directions.
struct Relay {
  Relay(Pty& f, Pty& p) : follower_side(f), proxy_side(p) {}
  Pty& follower_side;
  Pty& proxy_side;
  bool forward = true;  // false: the follower's line is cut (nothing passes)
  Receiver from_follower, from_proxy;
  std::vector<std::pair<uint64_t, msg::Command>> commands;  // µs on CLOCK_MONOTONIC
  std::vector<std::pair<uint64_t, msg::NavState>> navs;
  std::vector<std::pair<uint64_t, msg::Heartbeat>> heartbeats;

  void pump(int from, int to, Receiver& rx, bool to_proxy) {
    uint8_t buf[512];
    ssize_t n;
    while (from >= 0 && (n = ::read(from, buf, sizeof buf)) > 0) {
      if (forward && to >= 0) (void)!::write(to, buf, size_t(n));
      const uint64_t now = steady_us(Clock::now());
      for (ssize_t i = 0; i < n; ++i) {
        if (!rx.push(buf[i])) continue;
        msg::Command c;
        msg::NavState s;
        msg::Heartbeat h;
        if (to_proxy && rx.decode(c)) commands.emplace_back(now, c);
        if (!to_proxy && rx.decode(s)) navs.emplace_back(now, s);
        if (!to_proxy && rx.id() == uint8_t(msg::MsgId::Heartbeat) && rx.decode(h))
          heartbeats.emplace_back(now, h);
      }
    }
  }
  bool run(double timeout_s, const std::function<bool()>& done) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
      pollfd p[2] = {{follower_side.master, POLLIN, 0}, {proxy_side.master, POLLIN, 0}};
      ::poll(p, 2, 5);
      pump(follower_side.master, forward ? proxy_side.master : -1, from_follower, true);
      pump(proxy_side.master, forward ? follower_side.master : -1, from_proxy, false);
      if (done && done()) return true;
    }
    return done ? done() : true;
  }
};

// The follower's CSV log, read by the SITL's CSV reader. The log is complete when it is
// read (the follower has exited), so every data line must be a row: none may be torn.
struct Csv : sitl::CsvTable {
  explicit Csv(const std::string& text) : sitl::CsvTable(sitl::parse_csv(text)) {
    const auto lines = std::count(text.begin(), text.end(), '\n');
    REQUIRE(size_t(lines) == rows.size() + 1);  // the header and one row per line
  }
  std::string at(size_t row, const std::string& n) const { return rows.at(row).at(col(n)); }
  double num(size_t row, const std::string& n) const { return std::stod(at(row, n)); }
};

// Renders the replay directory: hold, move right, settle, loss (balls gone).
void render_frames(const std::string& dir) {
  render::Renderer renderer;
  const geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
  auto scene = [&](double leader_right_m, double speed_m_s, bool balls, uint64_t seed) {
    render::Scene s;
    render::RelativePose p;
    p.follower_in_pattern_m = {1.6, -leader_right_m, 0.0};  // the follower is left of it
    p.leader_velocity_m_s = {0.0, speed_m_s, 0.0};          // world NED: east = right
    render::set_relative_pose(&s, p, mount);
    s.show_pattern = balls;
    s.seed = seed;
    return s;
  };
  int index = 0;
  auto name = [&](int i) {
    char b[64];
    std::snprintf(b, sizeof b, "/f%04d.pgm", i);
    return dir + b;
  };
  auto write = [&](const render::Scene& s) {
    render::GroundTruth truth;
    const std::vector<uint8_t> px = renderer.render(s, &truth);
    imageio::write_pgm(name(index++), px.data(), 640, 480, {"tandem bayer=RGGB"});
  };
  auto repeat_last = [&](int count) {
    const std::string target = name(index - 1);
    for (int i = 0; i < count; ++i)
      std::filesystem::create_symlink(target, name(index++));
  };
  write(scene(0, 0, true, 1));
  repeat_last(kHoldFrames - 1);
  for (int i = 0; i < kMoveFrames; ++i)
    write(scene(kLeaderSpeed_m_s * (i + 1) / kRateHz, kLeaderSpeed_m_s, true, 100 + uint64_t(i)));
  repeat_last(kSettleFrames);
  write(scene(kLeaderSpeed_m_s * kMoveFrames / kRateHz, 0, false, 500));
  repeat_last(kLossFrames - 1);
}

struct Rig {
  test::TempDir tmp{"follower-e2e"};
  std::string dir = tmp.path;
  Pty follower_pty, proxy_pty;
  Relay relay{follower_pty, proxy_pty};
  std::unique_ptr<Process> sim, proxy, follower;
  std::string nav_port, at_port;
  int stdin_fd = -1;

  // CLOCK_MONOTONIC of the emulator's time zero, as it reports it: a sanitized or loaded
  // tandem starts up to 0.5 s after its launch, which would shift every truth time.
  uint64_t sim_start_us = 0;
  void start_sim() {
    sim = std::make_unique<Process>(
        std::vector<std::string>{TANDEM_CLI_BIN, "drone-sim", "--navdata-port", "0", "--at-port",
                                 "0", "--seed", "3", "--log", dir + "/truth.csv"},
        dir + "/sim.log");
    std::istringstream in(sim->wait_for_line("listening", 10));
    std::string w;
    while (in >> w) {
      if (w == "navdata") in >> nav_port;
      if (w == "at") in >> at_port;
      if (w == "monotonic_us") in >> sim_start_us;
    }
    REQUIRE(!nav_port.empty());
    REQUIRE(sim_start_us > 0);
  }
  void start_proxy() {
    proxy = std::make_unique<Process>(
        std::vector<std::string>{TANDEM_PROXY_BIN, "--serial", proxy_pty.path, "--drone",
                                 "127.0.0.1", "--navdata-port", nav_port, "--at-port", at_port,
                                 "--verbose"},
        dir + "/proxy.log");
  }
  // The follower with its stdin on a FIFO that this test writes operator lines to.
  void start_follower(const std::string& camera, const std::vector<std::string>& extra = {}) {
    const std::string fifo = dir + "/stdin";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    std::string cmd = "exec";
    for (const auto& a : follower_command())
      cmd += " '" + a + "'";
    for (const std::string& a :
         {std::string("--camera"), camera, std::string("--serial"), follower_pty.path,
          std::string("--config"), std::string(TANDEM_CONFIG_DIR "/follower.yaml"),
          std::string("--log"), dir + "/run.csv"})
      cmd += " '" + a + "'";
    for (const auto& a : extra)
      cmd += " '" + a + "'";
    follower = std::make_unique<Process>(
        std::vector<std::string>{"/bin/sh", "-c", cmd + " < " + fifo}, dir + "/follower.log");
    stdin_fd = ::open(fifo.c_str(), O_WRONLY);
    REQUIRE(stdin_fd >= 0);
  }
  void say(const std::string& line) { REQUIRE(::write(stdin_fd, line.data(), line.size()) > 0); }
  ~Rig() {
    if (stdin_fd >= 0) ::close(stdin_fd);
    for (auto* p : {&follower, &proxy, &sim})
      if (*p) (*p)->stop();
    UNSCOPED_INFO("follower log:\n"
                  << (follower ? follower->log() : "") << "\nproxy log:\n"
                  << (proxy ? proxy->log() : ""));
  }
};

}  // namespace

TEST_CASE("follower on replayed frames rolls after the leader then hovers on loss and lands",
          "[e2e]") {
  Rig rig;
  const std::string frames = rig.dir + "/frames";
  std::filesystem::create_directories(frames);
  render_frames(frames);
  rig.start_sim();
  rig.start_proxy();
  REQUIRE(rig.relay.run(20, [&] { return rig.relay.navs.size() >= 3; }));  // proxy streaming
  rig.start_follower("replay:" + frames + "@20");
  rig.say("start\n");

  // Take off, follow, lose the leader, land: the emulator reports landed again.
  auto landed_after_flight = [&] {
    bool flew = false;
    for (const auto& [t, n] : rig.relay.navs) {
      flew = flew || n.flags.has(msg::NavFlags::kFlying);
      if (flew && n.ctrl_state == msg::CtrlState::Landed) return true;
    }
    return false;
  };
  REQUIRE(rig.relay.run(60, landed_after_flight));
  rig.relay.run(1.0, nullptr);
  rig.say("quit\n");
  REQUIRE(rig.follower->wait_exit(10));
  CHECK(rig.follower->status() == 0);
  const std::string log = rig.follower->log();
  CAPTURE(log);
  CHECK(log.find("capture->Command latency p50") != std::string::npos);

  const Csv csv(test::read_text(rig.dir + "/run.csv"));
  // The log plots as it is: tandem replay-log draws it (matplotlib); TANDEM_E2E_KEEP=DIR
  // keeps the CSV and the PNG for a look.
  std::string plot_out;
  CHECK(test::run_command(
            {TANDEM_CLI_BIN, "replay-log", rig.dir + "/run.csv", "--png", rig.dir + "/plot.png"},
            &plot_out, 120) == 0);
  CAPTURE(plot_out);
  CHECK(test::read_text(rig.dir + "/plot.png").substr(1, 3) == "PNG");
  if (const char* keep = std::getenv("TANDEM_E2E_KEEP")) {
    for (const char* f : {"/run.csv", "/plot.png", "/truth.csv"})
      std::filesystem::copy_file(rig.dir + f, std::string(keep) + f,
                                 std::filesystem::copy_options::overwrite_existing);
  }
  // One row per frame until the quit (the replay may not have reached its end).
  const size_t move0 = kHoldFrames, settled = kHoldFrames + kMoveFrames + kSettleFrames - 1;
  REQUIRE(csv.rows.size() >= settled + 100);
  REQUIRE(csv.rows.size() <= size_t(kHoldFrames + kMoveFrames + kSettleFrames + kLossFrames));
  // The leader started moving while the follower followed it.
  REQUIRE(csv.at(move0, "state") == "Follow");
  // Roll right after a leader moving right, its size the lateral gain times the offset.
  const double kp = 1.10, offset_m = kLeaderSpeed_m_s * kMoveFrames / kRateHz;
  for (size_t r = move0 + kMoveFrames / 2; r <= settled; ++r) {
    INFO("row " << r);
    CHECK(csv.at(r, "state") == "Follow");
    CHECK(csv.at(r, "command_mode") == "Move");
    CHECK(csv.num(r, "command_roll_frac") > 0.15);
    CHECK(std::abs(csv.num(r, "command_pitch_frac")) < 0.15);
  }
  CHECK(csv.num(settled, "command_roll_frac") == Approx(kp * offset_m).margin(0.12));
  // The proxy was sent those Commands: Move with roll right while the follower followed.
  const double t_move0 = csv.num(move0, "time_s"), t_settled = csv.num(settled, "time_s");
  double max_roll = 0;
  int moves = 0;
  for (const auto& [t, c] : rig.relay.commands) {
    if (t < uint64_t((t_move0 + 0.75) * 1e6) || t > uint64_t((t_settled + 0.05) * 1e6)) continue;
    CHECK(c.mode == msg::CommandMode::Move);
    CHECK(c.roll.to_double() > 0.15);
    max_roll = std::max(max_roll, c.roll.to_double());
    ++moves;
  }
  CHECK(moves >= 20);  // >= 50 Hz for 0.6 s (commands between frames too)
  // The first Command after the move that is not a Move (the hover on the loss): the
  // emulator brakes from then on. Under load it can arrive before the settled frame's
  // capture time plus the relay's latency, so the roll window ends before it.
  double t_first_hover = t_settled;
  for (const auto& [t, c] : rig.relay.commands)
    if (t > uint64_t((t_move0 + 0.75) * 1e6) && c.mode != msg::CommandMode::Move) {
      t_first_hover = std::min(t_settled, double(t) / 1e6);
      break;
    }
  // The emulator rolled right by about the commanded fraction of euler_angle_max (12 deg).
  const std::string truth = test::read_text(rig.dir + "/truth.csv");
  double truth_max = -1, truth_min = 1;
  const sitl::CsvTable truth_csv = sitl::parse_csv(truth);  // the emulator may still write
  const size_t t_col = truth_csv.col("t_s"), roll_col = truth_csv.col("roll_rad");
  for (const auto& row : truth_csv.rows) {
    // Within the move window (emulator time, 0.3 s for the attitude to respond), up to
    // the loss: the hover then brakes with a roll to the left, as the real drone does.
    const double t = std::stod(row.at(t_col)) + double(rig.sim_start_us) / 1e6;
    if (t < t_move0 + 0.75 + 0.3 || t > t_first_hover - 0.1) continue;
    const double roll = std::stod(row.at(roll_col));
    truth_max = std::max(truth_max, roll);
    truth_min = std::min(truth_min, roll);
  }
  const double euler_max_rad = 12.0 * M_PI / 180.0;
  CHECK(truth_max == Approx(max_roll * euler_max_rad).epsilon(0.35));
  CHECK(truth_min > 0);  // rolled right all along
  CHECK(truth.find(",landing,") != std::string::npos);

  // Marker loss: Hover within 100 ms of the last good pose (+ one 50 ms frame period and
  // the relay), the emulator hovering, then Land 5 s after the last good pose.
  size_t last_good = 0;
  for (size_t r = 0; r < csv.rows.size(); ++r)
    if (csv.at(r, "pose_valid") == "1") last_good = r;
  CHECK(last_good == settled);
  const uint64_t t_last_good = uint64_t(csv.num(last_good, "time_s") * 1e6);
  uint64_t t_hover = 0, t_land = 0;
  for (const auto& [t, c] : rig.relay.commands) {
    if (t <= t_last_good) continue;
    if (!t_hover && c.mode == msg::CommandMode::Hover) t_hover = t;
    if (!t_land && c.mode == msg::CommandMode::Land) t_land = t;
  }
  REQUIRE(t_hover > 0);
  REQUIRE(t_land > t_hover);
  CHECK(t_hover - t_last_good <= 170000);
  CHECK(double(t_land - t_last_good) / 1e6 == Approx(5.0).margin(0.15));
  bool hovering_seen = false;
  for (const auto& [t, n] : rig.relay.navs)
    if (t > t_hover && t < t_land && n.ctrl_state == msg::CtrlState::Hovering) hovering_seen = true;
  CHECK(hovering_seen);
}

TEST_CASE("follower: a serial port that vanishes mid-flight is reported and the proxy lands",
          "[e2e]") {
  Rig rig;
  const std::string frames = rig.dir + "/frames";
  std::filesystem::create_directories(frames);
  {
    render::Renderer renderer;
    render::Scene s;
    render::set_relative_pose(&s, render::RelativePose{}, geometry::CameraMount::paper_vertical());
    render::GroundTruth truth;
    const std::vector<uint8_t> px = renderer.render(s, &truth);
    imageio::write_pgm(frames + "/f0000.pgm", px.data(), 640, 480, {"tandem bayer=RGGB"});
    for (int i = 1; i < 1200; ++i)
      std::filesystem::create_symlink(frames + "/f0000.pgm",
                                      frames + "/f" + std::to_string(10000 + i) + ".pgm");
  }
  rig.start_sim();
  rig.start_proxy();
  REQUIRE(rig.relay.run(20, [&] { return rig.relay.navs.size() >= 3; }));
  rig.start_follower("replay:" + frames + "@20", {"--start"});
  REQUIRE(rig.relay.run(
      40, [&] { return rig.follower->log().find("-> Follow") != std::string::npos; }));
  // Unplug: the follower's pty goes away; nothing reaches the proxy any more.
  rig.relay.forward = false;
  ::close(rig.follower_pty.master);
  rig.follower_pty.master = -1;
  const size_t hb0 = rig.relay.heartbeats.size();
  auto proxy_level = [&](msg::FailsafeLevel l) {
    for (size_t i = hb0; i < rig.relay.heartbeats.size(); ++i)
      if (rig.relay.heartbeats[i].second.failsafe == l) return true;
    return false;
  };
  REQUIRE(rig.relay.run(10, [&] { return proxy_level(msg::FailsafeLevel::Land); }));
  CHECK(proxy_level(msg::FailsafeLevel::Hover));
  CHECK(rig.follower->running());  // no crash
  const std::string log = rig.follower->log();
  CHECK(log.find("serial " + rig.follower_pty.path + ": ") != std::string::npos);
  CHECK(log.find("the drone-proxy's failsafe hovers and lands the drone") != std::string::npos);
  // Given up after 10 s without the port: exit 1, one line saying so.
  const bool exited = rig.follower->wait_exit(20);
  CAPTURE(rig.follower->log());
  REQUIRE(exited);
  CHECK(rig.follower->status() == 1);
  CHECK(rig.follower->log().find("lost for 10 s: giving up") != std::string::npos);
}

TEST_CASE("follower with stdin closed exits 0 once the drone has landed", "[e2e]") {
  Rig rig;
  rig.start_sim();
  rig.start_proxy();
  REQUIRE(rig.relay.run(20, [&] { return rig.relay.navs.size() >= 3; }));
  // Nothing to see (a simulation camera nobody writes to): take off, give up acquiring
  // after 0.5 s, land. With stdin closed nobody can start another flight: exit.
  const std::string cfg = rig.dir + "/short-acquire.yaml";
  std::ofstream(cfg) << "supervisor:\n  acquire_timeout_ms: 500\n";
  rig.start_follower("sim:" + rig.dir + "/camera.sock", {"--config", cfg, "--start"});
  ::close(rig.stdin_fd);
  rig.stdin_fd = -1;
  REQUIRE(rig.relay.run(60, [&] { return !rig.follower->running(); }));
  const std::string log = rig.follower->log();
  CAPTURE(log);
  CHECK(rig.follower->status() == 0);
  CHECK(log.find("operator: stdin closed; exiting once the drone is on the ground") !=
        std::string::npos);
  CHECK(log.find("(AcquireTimeout)") != std::string::npos);
  CHECK(log.find("finished: Landed") != std::string::npos);
  bool flew = false, landed_after = false;
  for (const auto& [t, n] : rig.relay.navs) {
    flew = flew || n.flags.has(msg::NavFlags::kFlying);
    landed_after = flew && n.ctrl_state == msg::CtrlState::Landed;
  }
  CHECK(landed_after);

  // Without --start, stdin closed: nothing can ever start it.
  Pty pty;
  std::string cmd = "exec";
  for (const auto& a : follower_command())
    cmd += " '" + a + "'";
  cmd += " --camera 'sim:" + rig.dir + "/idle.sock' --serial '" + pty.path + "' --config '" + cfg +
         "' --log '" + rig.dir + "/idle.csv' < /dev/null";
  std::string out;
  CHECK(test::run_command({"/bin/sh", "-c", cmd}, &out, 30) == 0);
  CHECK(out.find("stdin closed before a start: nothing to do (use --start)") != std::string::npos);
}

TEST_CASE("follower: usage and configuration errors exit 2 with one line", "[e2e]") {
  test::TempDir tmp("follower-args");
  const std::string d = tmp.path, cfg = TANDEM_CONFIG_DIR "/follower.yaml";
  std::filesystem::create_directories(d + "/frames");
  {
    std::ofstream(d + "/frames/a.pgm") << "P5\n640 480\n65535\n";
    std::ofstream(d + "/bad.yaml") << "control:\n  roll: [1, 2\n";
    std::ofstream(d + "/unknown.yaml") << "control:\n  roll:\n    kp: 1.0\n";
  }
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<std::string> ok_serial = {"--serial", "/dev/null"};
  const Case cases[] = {
      {{"--serial", "/dev/null", "--config", cfg, "--log", d + "/l.csv"},
       "--camera URI is required"},
      {{"--camera", "usb:0", "--serial", "/dev/null", "--config", cfg, "--log", d + "/l.csv"},
       "--camera 'usb:0': unknown camera type 'usb'"},
      {{"--camera", "v4l2:/nonexistent/video0", "--serial", "/dev/null", "--config", cfg, "--log",
        d + "/l.csv"},
       "camera /nonexistent/video0: cannot open (No such file or directory)"},
      {{"--camera", "replay:" + d + "/frames", "--serial", "/dev/null", "--config", cfg, "--log",
        d + "/l.csv"},
       "a.pgm: PGM maxval 65535 (8-bit only)"},
      {{"--camera", "replay:" + d, "--serial", "/dev/null", "--config", d + "/bad.yaml", "--log",
        d + "/l.csv"},
       "bad.yaml"},
      {{"--camera", "replay:" + d, "--serial", "/dev/null", "--config", d + "/unknown.yaml",
        "--log", d + "/l.csv"},
       "control.roll.kp"},
      {{"--camera", "sim:" + d + "/s.sock", "--serial", "/nonexistent/ttyO3", "--config", cfg,
        "--log", d + "/l.csv"},
       "cannot open /nonexistent/ttyO3: No such file or directory"},
      {{"--camera", "sim:" + d + "/s.sock", "--serial", "/dev/null", "--config", cfg, "--log",
        d + "/l.csv"},
       "/dev/null is not a serial port"},
      {{"--camera", "sim:" + d + "/s.sock", "--serial", "/dev/null", "--config", cfg, "--log",
        d + "/l.csv", "--baud", "1234"},
       "unsupported --baud 1234 (use 115200)"},
  };
  for (const Case& c : cases) {
    auto cmd = follower_command();
    cmd.insert(cmd.end(), c.args.begin(), c.args.end());
    std::string out;
    const int status = test::run_command(cmd, &out, 60);
    CAPTURE(out);
    CHECK(status == 2);
    CHECK(out.find(c.message) != std::string::npos);
    CHECK(out.find("follower: ") == 0);
  }
  auto help = follower_command();
  help.push_back("--help");
  std::string out;
  CHECK(test::run_command(help, &out, 60) == 0);
  CHECK(out.find("usage: follower --camera URI") == 0);
}
