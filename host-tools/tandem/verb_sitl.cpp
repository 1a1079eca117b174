// tandem sitl: real-binary software-in-the-loop (docs/sitl.md). A thin verb: options
// and files to tandem::sitl::SitlOptions, then tandem::sitl::run_sitl (host-tools/sitl).
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "data_root.hpp"
#include "tandem/sim/closed_loop.hpp"
#include "tandem/sitl/supervisor.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {

namespace fs = std::filesystem;

struct SitlArgs {
  sitl::SitlOptions o;
  std::vector<std::string> set, proxy_kills, console_noise, occlusions;
  std::vector<double> follower_kills;
  std::string ber, loss, reorder;
  std::string dir = data_root() + "/host-tools/sim/scenarios";
  long seed = 1;
};

void on_signal(int) {
  sitl::request_stop();
}

std::string read_text(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw Failure("cannot read " + p, Exit::Usage);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void need_file(const std::string& path, const std::string& what, const std::string& hint) {
  if (!fs::exists(path)) throw Failure(what + " " + path + " not found: " + hint, Exit::Usage);
}

sitl::FaultOptions faults(const SitlArgs& a) {
  sitl::FaultOptions f;
  for (const auto& k : a.proxy_kills)
    f.proxy_kills.push_back(sitl::parse_proxy_kill(k));
  f.follower_kills_s = a.follower_kills;
  for (const auto& w : a.console_noise)
    f.console_noise.push_back(sitl::parse_window(w, "--console-noise " + w, 0.5));
  for (const auto& w : a.occlusions)
    f.occlusions.push_back(sitl::parse_window(w, "--occlude " + w, 3.0));
  if (!a.ber.empty()) f.serial_ber = sitl::parse_rate(a.ber, "--ber");
  if (!a.loss.empty()) f.navdata_loss = sitl::parse_rate(a.loss, "--navdata-loss");
  if (!a.reorder.empty()) f.navdata_reorder = sitl::parse_rate(a.reorder, "--navdata-reorder");
  sitl::schedule(f, a.o.duration_s);  // rejects overlaps and events after the end
  return f;
}

void check_binaries(const sitl::Binaries& b) {
  need_file(b.leader_elf, "leader firmware", "build it (make firmware) or pass --leader-elf");
  need_file(b.proxy, "drone-proxy",
            b.proxy_native ? "build it (cmake --build --preset host-only) or pass --proxy"
                           : "build the armel proxy (cmake --preset arm && cmake --build --preset "
                             "arm) or pass --proxy, or use --proxy-native");
  need_file(b.follower, "follower program",
            b.follower_armhf ? "build the armhf follower (the host preset's sub-armhf) or pass "
                               "--follower"
                             : "build it (cmake --build --preset host-only) or pass --follower");
}

void run(SitlArgs& a, Context& ctx) {
  if (!(a.o.duration_s > 0) || a.o.duration_s > 3600)
    throw Failure("--duration must be in (0, 3600] seconds", Exit::Usage);
  std::vector<std::string> sets = a.set;
  sets.push_back("seed=" + std::to_string(a.seed));
  sim::Scenario s;
  follower::FollowerConfig fc;
  std::string yaml;
  try {
    s = sim::load_scenario(a.o.scenario, a.dir, sets);
    fc = sim::follower_config_for(s, data_root());
    const std::string path =
        s.follower_config[0] == '/' ? s.follower_config : data_root() + "/" + s.follower_config;
    yaml = sitl::follower_yaml_with_variant(read_text(path), s.controller);
    a.o.faults = faults(a);
  } catch (const std::invalid_argument& e) {  // ScenarioError, FaultError
    throw Failure(e.what(), Exit::Usage);
  }
  if (s.leader_mode != sim::LeaderMode::Firmware)
    throw Failure("scenario " + s.name +
                      " has a fixed leader: SITL flies the leader firmware "
                      "(use line, hover, circle or figure-eight)",
                  Exit::Usage);
  a.o.seed = uint64_t(a.seed);
  if (a.o.out_dir.empty()) a.o.out_dir = "sitl-out/" + s.name + "-seed" + std::to_string(a.seed);
  a.o.bin.tandem = fs::read_symlink("/proc/self/exe").string();
  check_binaries(a.o.bin);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);
  try {
    if (sitl::run_sitl(a.o, s, fc, yaml) != 0) ctx.exit_code = Exit::Failed;
  } catch (const std::runtime_error& e) {
    throw Failure(e.what());
  }
}

}  // namespace

void add_sitl(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand(
      "sitl", "Software in the loop: the real programs as processes, in real time (docs/sitl.md)");
  static SitlArgs a;
  a.o.bin.leader_elf = TANDEM_DEFAULT_LEADER_ELF;
  a.o.bin.proxy = TANDEM_DEFAULT_PROXY_ARMEL;
  a.o.bin.follower = TANDEM_DEFAULT_FOLLOWER;
  cmd->add_option("scenario", a.o.scenario, "Scenario name or YAML (host-tools/sim/scenarios)")
      ->required();
  cmd->add_option("--duration", a.o.duration_s, "Wall-clock seconds to fly")->required();
  cmd->add_option("--out", a.o.out_dir, "Run directory (default sitl-out/SCENARIO-seedN)");
  cmd->add_option("--seed", a.seed, "Seed of both emulators, the scene and the faults")
      ->capture_default_str();
  cmd->add_option("--set", a.set, "Override a scenario key (key=value), as tandem sim");
  cmd->add_option("--scenario-dir", a.dir, "Where scenario names are looked up");
  cmd->add_option("--leader-elf", a.o.bin.leader_elf, "Leader firmware ELF")->capture_default_str();
  cmd->add_option("--proxy", a.o.bin.proxy, "drone-proxy binary (armel, run under qemu-arm)")
      ->capture_default_str();
  cmd->add_flag("--proxy-native", a.o.bin.proxy_native,
                "The proxy given by --proxy is a host build: no qemu-arm");
  cmd->add_option("--follower", a.o.bin.follower, "follower program")->capture_default_str();
  cmd->add_flag("--follower-armhf", a.o.bin.follower_armhf,
                "Run the armhf follower (default " TANDEM_DEFAULT_FOLLOWER_ARMHF
                " unless --follower) under qemu-arm -cpu cortex-a8");
  cmd->add_flag("--full-frames", a.o.full_frames, "Render every frame in full");
  cmd->add_flag("--quiet", a.o.quiet, "No status line");
  cmd->add_option("--kill-proxy", a.proxy_kills,
                  "leader@T[+D] or follower@T[+D]: SIGKILL that proxy at T s, restart it D s "
                  "later (default 3)");
  cmd->add_option("--kill-follower", a.follower_kills, "SIGKILL the follower program at T s");
  cmd->add_option("--ber", a.ber, "Bit error rate on both serial lines, both ways (1e-3)");
  cmd->add_option("--console-noise", a.console_noise,
                  "T[+D]: kernel-console text on the leader's line from T for D s (0.5)");
  cmd->add_option("--navdata-loss", a.loss, "Navdata datagram loss, both drones (0.1, 10%)");
  cmd->add_option("--navdata-reorder", a.reorder, "Probability of holding a datagram back one");
  cmd->add_option("--occlude", a.occlusions, "T[+D]: hide the markers from T for D s (3)");
  cmd->callback([&ctx, cmd] {
    if (a.o.bin.follower_armhf && cmd->count("--follower") == 0)
      a.o.bin.follower = TANDEM_DEFAULT_FOLLOWER_ARMHF;
    if (a.o.bin.proxy_native && cmd->count("--proxy") == 0)
      a.o.bin.proxy = TANDEM_DEFAULT_PROXY_NATIVE;
    run(a, ctx);
  });
}

}  // namespace tandem::cli
