// The pure parts of tandem sitl: fault flags and schedule, impairments, line taps, the
// process plan, the status line, the metrics join, and the emulator's truth datagrams.
#include <catch2/catch.hpp>
#include <cmath>

#include "tandem/link.hpp"
#include "tandem/sim/truth_wire.hpp"
#include "tandem/sitl/faults.hpp"
#include "tandem/sitl/impairments.hpp"
#include "tandem/sitl/line_tap.hpp"
#include "tandem/sitl/metrics.hpp"
#include "tandem/sitl/plan.hpp"
#include "tandem/sitl/status.hpp"

using namespace tandem;
using namespace tandem::sitl;

TEST_CASE("sitl fault flags parse and bad ones name the flag", "[sitl]") {
  const ProxyKill k = parse_proxy_kill("follower@20+2.5");
  CHECK(k.drone == Drone::Follower);
  CHECK(k.window.at_s == 20);
  CHECK(k.window.for_s == 2.5);
  CHECK(parse_proxy_kill("leader@7").window.for_s == 3);
  CHECK(parse_window("4", "--occlude", 3).for_s == 3);
  CHECK(parse_rate("10%", "--navdata-loss") == Approx(0.1));
  CHECK(parse_rate("1e-3", "--ber") == Approx(0.001));
  CHECK_THROWS_WITH(parse_proxy_kill("both@3"), Catch::Contains("leader@T[+D] or follower@T[+D]"));
  CHECK_THROWS_WITH(parse_proxy_kill("leader"), Catch::Contains("leader@T[+D]"));
  CHECK_THROWS_WITH(parse_window("x+1", "--occlude x+1", 3), Catch::Contains("--occlude x+1"));
  CHECK_THROWS_WITH(parse_rate("1", "--navdata-loss"), Catch::Contains("[0, 1)"));
  CHECK_THROWS_WITH(parse_rate("-0.1", "--ber"), Catch::Contains("--ber"));
}

TEST_CASE("sitl fault schedule is in time order and rejects overlaps and late events", "[sitl]") {
  FaultOptions f;
  f.proxy_kills.push_back(parse_proxy_kill("follower@10+3"));
  f.follower_kills_s.push_back(5);
  f.occlusions.push_back({12, 0.3});
  const auto ev = schedule(f, 30);
  REQUIRE(ev.size() == 5);
  CHECK(ev[0].action == FaultAction::KillFollower);
  CHECK(ev[1].action == FaultAction::KillProxy);
  CHECK(ev[2].action == FaultAction::OcclusionStart);
  CHECK(ev[3].action == FaultAction::OcclusionStop);
  CHECK(ev[3].t_s == Approx(12.3));
  CHECK(ev[4].action == FaultAction::RestartProxy);
  CHECK(occluded(f, 12.1));
  CHECK_FALSE(occluded(f, 12.4));
  CHECK_THROWS_WITH(schedule(f, 11), Catch::Contains("after the run's end"));
  f.proxy_kills.push_back(parse_proxy_kill("follower@12+1"));
  CHECK_THROWS_WITH(schedule(f, 30), Catch::Contains("overlap"));
  f.proxy_kills.back().drone = Drone::Leader;
  CHECK_NOTHROW(schedule(f, 30));
}

TEST_CASE("sitl bit errors flip bits at the requested rate reproducibly", "[sitl]") {
  for (double ber : {1e-3, 1e-2}) {
    BitFlipper a(ber, 7), b(ber, 7);
    std::vector<uint8_t> x(200000, 0x55), y = x, clean = x;
    a.apply(x.data(), x.size());
    for (size_t i = 0; i < y.size(); i += 1000)  // chunking does not change the stream
      b.apply(y.data() + i, 1000);
    CHECK(x == y);
    uint64_t diff = 0;
    for (size_t i = 0; i < x.size(); ++i)
      diff += uint64_t(__builtin_popcount(unsigned(x[i] ^ clean[i])));
    CHECK(diff == a.bits_flipped());
    const double expect = ber * 8 * double(x.size());
    CHECK(double(diff) == Approx(expect).epsilon(0.1));
  }
  BitFlipper none(0, 1);
  std::vector<uint8_t> z(1000, 0xAA);
  none.apply(z.data(), z.size());
  CHECK(none.bits_flipped() == 0);
  CHECK(z == std::vector<uint8_t>(1000, 0xAA));
}

TEST_CASE("sitl packet impairment drops and reorders as asked and never duplicates", "[sitl]") {
  PacketImpairment p(0.1, 0.05, 3);
  std::vector<int> out;
  for (int i = 0; i < 10000; ++i)
    for (const auto& d : p.on_datagram({uint8_t(i & 0xFF), uint8_t(i >> 8)}))
      out.push_back(d[0] | (d[1] << 8));
  CHECK(double(p.dropped()) / 10000 == Approx(0.1).epsilon(0.15));
  CHECK(p.reordered() > 300);
  size_t inversions = 0;
  for (size_t i = 1; i < out.size(); ++i)
    inversions += out[i] < out[i - 1] ? 1 : 0;
  CHECK(inversions > 0);
  CHECK(inversions <= p.reordered());
  CHECK(out.size() + p.dropped() + 1 >= 10000);  // at most the last one still held
  std::sort(out.begin(), out.end());
  CHECK(std::adjacent_find(out.begin(), out.end()) == out.end());
}

TEST_CASE("sitl line tap counts rejected frames and never lets a corrupted one through", "[sitl]") {
  Sender tx;
  LineTap tap(1e-2, 5);
  for (int i = 0; i < 2000; ++i) {
    msg::Command c;
    c.mode = msg::CommandMode::Move;
    c.roll = decltype(c.roll)::from_double(0.001 * (i % 100));
    uint8_t buf[frame::kMaxEncoded];
    const uint8_t n = tx.encode(c, buf, sizeof buf);
    tap.pass(buf, n);
  }
  const LineCounters& k = tap.counters();
  CHECK(k.frames_sent == 2000);
  CHECK(k.bits_flipped > 1000);
  // A frame of ~20 bytes arrives intact with probability 0.99^160 = 20 % at 1e-2; a flipped
  // delimiter can split one frame into two rejected pieces.
  CHECK(k.frames_rejected > 1000);
  CHECK(k.frames_delivered > 300);
  CHECK(k.frames_forged == 0);
  CHECK(tap.delivered_of(msg::MsgId::Command) == k.frames_delivered);
}

TEST_CASE("sitl plan: emulators on distinct loopback addresses and proxies under qemu-arm",
          "[sitl]") {
  SitlOptions o;
  o.out_dir = "/tmp/run";
  o.bin = {"/bin/tandem", "/arm/drone-proxy", false, "/bin/follower", false, "/avr/leader.elf"};
  sim::Scenario s;
  s.gust_sd_m_s = 0.1;
  s.gust_tau_s = 2;
  s.seed = 7;
  s.start_yaw_deg = 30;
  const ProcessSpec l = emulator_spec(o, s, Drone::Leader, 4000);
  const ProcessSpec f = emulator_spec(o, s, Drone::Follower, 4001);
  // Both feel tandem sim's wind: the scenario's gusts and seed; the follower turned by its yaw.
  auto after = [](const ProcessSpec& p, const char* flag) {
    const auto i = std::find(p.argv.begin(), p.argv.end(), flag);
    return i == p.argv.end() || i + 1 == p.argv.end() ? std::string() : *(i + 1);
  };
  CHECK(after(l, "--gusts") == "0.1");
  CHECK(after(f, "--gusts-tau") == "2");
  CHECK(after(f, "--gusts-seed") == "7");
  CHECK(after(l, "--gusts-yaw-deg") == "0");
  CHECK(after(f, "--gusts-yaw-deg") == "30");
  CHECK(l.name == "leader-sim");
  CHECK(l.log == "/tmp/run/leader-sim.log");
  CHECK(std::find(l.argv.begin(), l.argv.end(), "127.0.0.2") != l.argv.end());
  CHECK(std::find(f.argv.begin(), f.argv.end(), "127.0.0.3") != f.argv.end());
  CHECK(std::find(l.argv.begin(), l.argv.end(), "127.0.0.1:4000") != l.argv.end());
  DroneEndpoints e{"127.0.0.3", "127.0.0.5", 1234, 1235, 0};
  const ProcessSpec p = proxy_spec(o, Drone::Follower, e, "/dev/pts/9");
  CHECK(p.argv[0] == "qemu-arm");
  CHECK(p.argv[2] == "arm926");
  CHECK(std::find(p.argv.begin(), p.argv.end(), "127.0.0.5") != p.argv.end());
  o.bin.proxy_native = true;
  CHECK(proxy_spec(o, Drone::Follower, e, "/dev/pts/9").argv[0] == "/arm/drone-proxy");
  CHECK(follower_spec(o, "/tmp/run/camera.sock", "/dev/pts/8").argv[0] == "/bin/follower");
  o.bin.follower_armhf = true;
  const ProcessSpec fh = follower_spec(o, "/tmp/run/camera.sock", "/dev/pts/8");
  CHECK(fh.argv[2] == "cortex-a8");
  CHECK(std::find(fh.argv.begin(), fh.argv.end(), "sim:/tmp/run/camera.sock") != fh.argv.end());
  CHECK(follower_yaml_with_variant("a: 1\ncontroller:\n  variant: paper   # x\n", "improved") ==
        "a: 1\ncontroller:\n  variant: improved   # x\n");
  CHECK_THROWS(follower_yaml_with_variant("a: 1\n", "paper"));
}

TEST_CASE("sitl status line shows states and rates over the last interval", "[sitl]") {
  StatusSample a, b;
  a.t_s = 10;
  b.t_s = 12;
  b.leader_mission = "Fly";
  b.follower_state = "Follow";
  b.follower_pose_hz = 60;
  b.follower_frame_hz = 60;
  a.follower.navstates = 0;
  b.follower.navstates = 400;
  b.follower.to_proxy.frames_rejected = 3;
  b.children_running = 5;
  b.children_total = 5;
  const std::string s = status_line(a, b);
  CHECK_THAT(s, Catch::Contains("leader Fly"));
  CHECK_THAT(s, Catch::Contains("follower Follow"));
  CHECK_THAT(s, Catch::Contains("pose 60.0/s"));
  CHECK_THAT(s, Catch::Contains("F nav 200/s"));
  CHECK_THAT(s, Catch::Contains("rej 3"));
  CHECK_THAT(s, Catch::Contains("procs 5/5"));
}

TEST_CASE("sitl metrics join the scene's truth and the follower's CSV by capture time", "[sitl]") {
  std::vector<SceneRow> scene;
  std::string csv =
      "time_s,pose_valid,raw_x_m,raw_y_m,raw_z_m,setpoint_x_m,setpoint_y_m,setpoint_z_m,state\n";
  for (int i = 0; i < 100; ++i) {
    SceneRow r;
    r.capture_us = 5000000000ull + uint64_t(i) * 16667;
    r.t_s = i / 60.0;
    r.true_m = {1.6 + 0.01, 0.02, 0};
    r.leader_flying_figure = i >= 20;
    scene.push_back(r);
    char b[200];
    // Rows 50..59 without a pose; the estimate 3 cm off the setpoint in y.
    std::snprintf(b, sizeof b, "%.6f,%d,1.6,0.03,0,1.6,0,0,%s\n", double(r.capture_us) * 1e-6,
                  i >= 50 && i < 60 ? 0 : 1, i >= 10 ? "Follow" : "TakeOff");
    csv += b;
  }
  csv += "5000099.9";  // a torn last line is ignored
  const SitlMetrics m = compute_metrics(scene, csv, 0);
  CHECK(m.frames_matched == 100);
  CHECK(m.followed);
  CHECK(m.window_open_s == Approx(20 / 60.0));
  CHECK(m.frames_in_window == 80);
  CHECK(m.frames_pose_in_window == 70);
  CHECK(m.pose_in_window_pct() == Approx(87.5));
  CHECK(m.paper.axis[1].rmse_cm == Approx(3.0));
  CHECK(m.truth.axis[0].rmse_cm == Approx(1.0));
  CHECK_THROWS_WITH(compute_metrics(scene, "time_s,state\n1,Follow\n", 0),
                    Catch::Contains("pose_valid"));
}

TEST_CASE("drone-sim truth datagrams round-trip and reject other datagrams", "[sitl]") {
  sim::TruthSample s;
  s.t_s = 12.5;
  s.sequence = 77;
  s.state.x_m = -1.25;
  s.state.altitude_m = 1.2;
  s.state.yaw_rad = -3.0;
  s.state.phase = sim::FlightPhase::Flying;
  uint8_t buf[sim::kTruthDatagramBytes];
  sim::encode_truth(s, buf);
  sim::TruthSample d;
  REQUIRE(sim::decode_truth(buf, sizeof buf, &d));
  CHECK(d.t_s == 12.5);
  CHECK(d.sequence == 77);
  CHECK(d.state.x_m == -1.25);
  CHECK(d.state.yaw_rad == -3.0);
  CHECK(d.state.phase == sim::FlightPhase::Flying);
  CHECK_FALSE(sim::decode_truth(buf, sizeof buf - 1, &d));
  buf[0] = 'X';
  CHECK_FALSE(sim::decode_truth(buf, sizeof buf, &d));
}
