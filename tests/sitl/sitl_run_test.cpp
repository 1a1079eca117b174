// tandem sitl end to end: every shipped program as its own process, in real time (SITL is
// real time by nature: these tests wait on conditions with deadlines, never on fixed
// sleeps). Short line missions (the leader's settle time cut to 6 s so the figure starts
// early); the faults of docs/sitl.md, each checked for its documented outcome; and that
// no process is left behind on exit, on SIGINT, when a child dies or when the supervisor
// itself is killed.
#include <signal.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/process.hpp"

using nlohmann::json;
using tandem::test::Process;
using tandem::test::read_text;
using tandem::test::TempDir;
using tandem::test::wait_until;

namespace {

std::vector<std::string> sitl_command(const std::string& dir, double duration_s,
                                      const std::vector<std::string>& extra) {
  std::vector<std::string> v = {
      TANDEM_CLI_BIN, "sitl", "line",  "--duration",       std::to_string(duration_s),
      "--out",        dir,    "--set", "leader.settle_s=6"};
  v.insert(v.end(), extra.begin(), extra.end());
  return v;
}

std::vector<pid_t> run_pids(const std::string& dir) {
  std::istringstream in(read_text(dir + "/pids.txt"));
  std::vector<pid_t> v;
  std::string name;
  pid_t pid;
  while (in >> name >> pid)
    v.push_back(pid);
  return v;
}

bool all_gone(const std::vector<pid_t>& pids) {
  for (pid_t p : pids)
    if (::kill(p, 0) == 0 || errno != ESRCH) return false;
  return true;
}

json result(const std::string& dir) {
  const std::string text = read_text(dir + "/result.json");
  REQUIRE(!text.empty());
  return json::parse(text);
}

uint64_t forged(const json& r) {
  uint64_t n = 0;
  for (const char* link : {"leader_link", "follower_link"})
    for (const char* dir : {"to_controller", "to_proxy"})
      n += r[link][dir]["frames_forged"].get<uint64_t>();
  return n;
}

// Runs tandem sitl to its end; returns result.json.
json fly(const std::string& dir, double duration_s, const std::vector<std::string>& extra) {
  Process p(sitl_command(dir, duration_s, extra), dir + "-sitl.log");
  const bool exited = p.wait_exit(duration_s + 60);
  CAPTURE(p.log());
  REQUIRE(exited);
  CHECK(p.status() == 0);
  CHECK(all_gone(run_pids(dir)));
  return result(dir);
}

// Whether the machine gave the run real time: the scene kept its 60 Hz (< 5 % of camera
// periods missed). On an oversubscribed machine the proxies, simavr and the follower miss
// their deadlines and the failsafes fire as they should; then only the checks that hold
// whatever the timing are made (no forged frame, nothing left behind, the fault applied).
bool had_real_time(const json& r) {
  const double written = r["scene"]["frames_written"].get<double>();
  const double drops = r["scene"]["drops"].get<double>();
  if (drops < 0.05 * (written + drops)) return true;
  WARN("the machine did not give this run real time ("
       << drops << " camera periods missed of " << written + drops << "): flight checks skipped");
  return false;
}

std::string faults_csv(const std::string& dir) {
  return read_text(dir + "/faults.csv");
}

}  // namespace

TEST_CASE(
    "sitl line mission: leader firmware and proxies under emulation with the follower in real time",
    "[sitl]") {
  TempDir tmp("sitl-line");
  const std::string dir = tmp.path + "/run";
  const json r = fly(dir, 28, {});
  CAPTURE(r.dump(2));
  CHECK(r["leader_firmware"]["started"] == true);
  CHECK(forged(r) == 0);
  // The follower levels its drone before the take-off (an untrimmed one hovers off its setpoint).
  CHECK_THAT(read_text(dir + "/follower-sim.log"), Catch::Contains("flat trim"));
  if (had_real_time(r)) {
    CHECK(r["followed"] == true);
    CHECK(r["frames"]["in_window"].get<int>() > 300);
    CHECK(r["frames"]["pose_in_window_pct"].get<double>() > 95);
    CHECK(r["follower_link"]["navstate_hz"].get<double>() > 12);  // demo navdata: 15 Hz
    CHECK(r["leader_link"]["navstate_hz"].get<double>() > 12);
    CHECK(r["leader_link"]["command_hz"].get<double>() > 20);
    CHECK(r["paper"]["axes"][1]["rmse_cm"].get<double>() < 30);
  }
  for (const auto& p : r["processes"])
    if (p.contains("starts")) CHECK(p["starts"] == 1);
  for (const char* f : {"/scene.csv", "/follower.csv", "/leader-sim.log", "/follower-proxy.log",
                        "/leader-truth.csv"})
    CHECK(!read_text(dir + f).empty());
}

#if TANDEM_SITL_ARMHF
// The armhf follower (the host preset's sub-armhf build) under qemu-arm -cpu cortex-a8, as
// it runs on the follower's board: a shorter run checked like the host build's.
TEST_CASE("sitl line mission with the armhf follower under qemu-arm -cpu cortex-a8", "[sitl]") {
  TempDir tmp("sitl-armhf");
  const std::string dir = tmp.path + "/run";
  const json r = fly(dir, 18, {"--follower-armhf"});
  CAPTURE(r.dump(2));
  CHECK(r["follower_binary"] == "armhf under qemu-arm -cpu cortex-a8");
  CHECK_THAT(read_text(dir + "/follower-sim.log"), Catch::Contains("flat trim"));
  CHECK(forged(r) == 0);
  if (had_real_time(r)) {
    CHECK(r["followed"] == true);
    CHECK(r["frames"]["in_window"].get<int>() > 200);
    CHECK(r["frames"]["pose_in_window_pct"].get<double>() > 95);
    CHECK(r["follower_link"]["navstate_hz"].get<double>() > 12);
    CHECK(r["follower_link"]["command_hz"].get<double>() > 30);  // >= 50 Hz when followed
    CHECK(r["paper"]["axes"][1]["rmse_cm"].get<double>() < 30);
  }
}
#endif

TEST_CASE("sitl stops every process on SIGINT or a child's death or its own death", "[sitl]") {
  TempDir tmp("sitl-stop");
  const auto started = [](const std::string& dir) {
    return [dir] { return run_pids(dir).size() >= 5 && !read_text(dir + "/follower.log").empty(); };
  };
  SECTION("SIGINT") {
    const std::string dir = tmp.path + "/int";
    Process p(sitl_command(dir, 120, {}), dir + "-sitl.log");
    REQUIRE(wait_until(started(dir), 30));
    ::kill(p.pid(), SIGINT);
    REQUIRE(p.wait_exit(20));
    CHECK(p.status() == 0);
    CHECK(wait_until([&] { return all_gone(run_pids(dir)); }, 5));
  }
  SECTION("a child dies") {
    const std::string dir = tmp.path + "/child";
    Process p(sitl_command(dir, 120, {}), dir + "-sitl.log");
    REQUIRE(wait_until(started(dir), 30));
    ::kill(run_pids(dir).at(0), SIGKILL);  // the leader's emulator
    REQUIRE(p.wait_exit(20));
    CHECK(p.status() == 1);
    CHECK_THAT(p.log(), Catch::Contains("leader-sim exited (signal 9)"));
    CHECK(wait_until([&] { return all_gone(run_pids(dir)); }, 5));
  }
  SECTION("the supervisor is killed") {
    const std::string dir = tmp.path + "/kill";
    Process p(sitl_command(dir, 120, {}), dir + "-sitl.log");
    REQUIRE(wait_until(started(dir), 30));
    ::kill(p.pid(), SIGKILL);
    REQUIRE(p.wait_exit(5));
    CHECK(wait_until([&] { return all_gone(run_pids(dir)); }, 5));  // PR_SET_PDEATHSIG
  }
}

TEST_CASE("sitl fault: the follower's proxy killed and restarted", "[sitl]") {
  TempDir tmp("sitl-proxy");
  const std::string dir = tmp.path + "/run";
  // Restarted 1 s later: back within the AR.Drone's 2 s com watchdog (qemu start ~0.3 s).
  const json r = fly(dir, 26, {"--kill-proxy", "follower@14+1"});
  const std::string f = faults_csv(dir);
  const std::string log = read_text(dir + "/follower.log");
  CAPTURE(f, log, r.dump(2));
  CHECK_THAT(f, Catch::Contains("restart follower-proxy"));
  CHECK_THAT(f, Catch::Contains("follower-proxy resumed,NavState again"));
  CHECK(r["processes"][3]["starts"] == 2);
  CHECK(forged(r) == 0);
  // Documented (docs/follower.md): no NavState for navstate_timeout_ms -> hover; back
  // within navstate_land_ms with the drone flying -> follow on; the restarted proxy keeps
  // the flying drone's take-off bit (docs/drone-proxy.md).
  CHECK_THAT(log, Catch::Contains("NavState lost"));
  if (had_real_time(r)) {
    CHECK_THAT(log, Catch::Contains("NavState back: Follow"));
    CHECK_THAT(log, !Catch::Contains("NavStateStale"));
    CHECK_THAT(read_text(dir + "/follower-proxy.log"), Catch::Contains("drone found flying"));
    CHECK_THAT(read_text(dir + "/follower-sim.log"), !Catch::Contains("com lost"));
  }
}

TEST_CASE("sitl fault: markers occluded for 0.3 s and for 3 s", "[sitl]") {
  TempDir tmp("sitl-occlude");
  const std::string dir = tmp.path + "/run";
  const json r = fly(dir, 28, {"--occlude", "14+0.3", "--occlude", "18+3"});
  const std::string f = faults_csv(dir);
  CAPTURE(f, r.dump(2));
  // Both shorter than lost_land_ms (5 s): hover at once. The 0.3 s one follows again on
  // the first pose. During the 3 s one the leader flies on along its line (about 0.5 m
  // sideways), so the follower either finds it again or, as documented, lands
  // lost_land_ms after the last pose (docs/sitl.md, fault table).
  size_t n = 0;
  for (size_t p = f.find("pose reacquired"); p != std::string::npos;
       p = f.find("pose reacquired", p + 1))
    ++n;
  const std::string log = read_text(dir + "/follower.log");
  CHECK_THAT(log, Catch::Contains("Follow -> Lost"));
  if (had_real_time(r)) {
    CHECK(n >= 1);
    CHECK_THAT(log, Catch::Contains("Lost -> Follow"));
    if (n == 1) CHECK_THAT(log, Catch::Contains("Lost -> Land (PoseLostTooLong)"));
  }
}

TEST_CASE(
    "sitl faults: bit errors 1e-3 with console noise and navdata loss then the follower "
    "killed",
    "[sitl]") {
  TempDir tmp("sitl-noise");
  const std::string dir = tmp.path + "/run";
  const json r = fly(dir, 28,
                     {"--ber", "1e-3", "--console-noise", "12+1", "--navdata-loss", "10%",
                      "--navdata-reorder", "5%", "--kill-follower", "22"});
  const std::string f = faults_csv(dir);
  CAPTURE(f, r.dump(2));
  CHECK(forged(r) == 0);  // no corrupted frame is ever acted on
  CHECK(r["follower_link"]["to_proxy"]["frames_rejected"].get<int>() > 0);
  CHECK(r["leader_firmware"]["console_noise_bytes"].get<int>() > 0);
  CHECK(r["navdata_relays"][1]["navdata_dropped"].get<int>() > 0);
  if (had_real_time(r)) CHECK(r["followed"] == true);
  // The proxy's own failsafe: hover 300 ms after the last Command, land after 2 s.
  CHECK_THAT(f, Catch::Contains("kill follower,SIGKILL; its drone flying"));
  CHECK_THAT(f, Catch::Contains("follower's drone landed"));
}

TEST_CASE("sitl fault: bit errors 1e-2 on both lines reject frames and act on none", "[sitl]") {
  TempDir tmp("sitl-ber");
  const std::string dir = tmp.path + "/run";
  const json r = fly(dir, 15, {"--ber", "1e-2"});
  CAPTURE(r.dump(2));
  CHECK(forged(r) == 0);
  for (const char* link : {"leader_link", "follower_link"})
    for (const char* d : {"to_controller", "to_proxy"})
      CHECK(r[link][d]["frames_rejected"].get<int>() > 0);
}
