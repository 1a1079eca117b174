// tandem sim: the closed-loop simulation of leader and follower (docs/simulation.md).
// One scenario and seed per process (stateless: scenario + seed -> result); --seeds runs
// several seeds as child processes of this program, --jobs at a time, and aggregates
// them; --sweep repeats that for each value of one scenario key.
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "data_root.hpp"
#include "tandem/sim/closed_loop.hpp"
#include "tandem/sim/report.hpp"
#include "verbs.hpp"

extern char** environ;

namespace tandem::cli {

namespace {

constexpr Exit kUsageError = Exit::Usage;
namespace fs = std::filesystem;

struct SimArgs {
  std::string scenario, out, leader_elf = default_leader_elf(),
                             dir = data_root() + "/host-tools/sim/scenarios", seeds, sweep;
  std::vector<std::string> set;
  long seed = -1;
  int jobs = 1;
  bool quiet = false;
};

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw Failure("cannot read " + p.string());
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw Failure("cannot write " + p.string());
}

sim::Scenario load(const SimArgs& a, const std::vector<std::string>& extra) {
  std::vector<std::string> sets = a.set;
  sets.insert(sets.end(), extra.begin(), extra.end());
  if (a.seed >= 0) sets.push_back("seed=" + std::to_string(a.seed));
  try {
    return sim::load_scenario(a.scenario, a.dir, sets);
  } catch (const sim::ScenarioError& e) {
    throw Failure(e.what(), kUsageError);
  }
}

follower::FollowerConfig follower_config(const sim::Scenario& s) {
  try {
    return sim::follower_config_for(s, data_root());
  } catch (const sim::ScenarioError& e) {
    throw Failure(e.what(), kUsageError);
  }
}

// One run in this process: files in `out`, the table on stdout.
void run_one(const SimArgs& a) {
  const sim::Scenario s = load(a, {});
  sim::SimOptions o;
  o.scenario = s;
  o.leader_elf = s.leader_mode == sim::LeaderMode::Firmware ? a.leader_elf : "";
  if (!o.leader_elf.empty() && !fs::exists(o.leader_elf))
    throw Failure("leader firmware " + o.leader_elf +
                      " not found: build it (make firmware) or pass --leader-elf",
                  kUsageError);
  o.follower = follower_config(s);
  const fs::path out = a.out.empty()
                           ? fs::path("sim-out") / (s.name + "-seed" + std::to_string(s.seed))
                           : fs::path(a.out);
  fs::create_directories(out);
  sim::Simulation simulation(o);
  const bool tty = !a.quiet && isatty(fileno(stderr));
  const sim::RunResult r = simulation.run([&](double t, double total) {
    if (!a.quiet)
      std::fprintf(stderr,
                   tty ? "\r  %s: %.0f / %.0f s simulated" : "  %s: %.0f / %.0f s simulated\n",
                   s.name.c_str(), t, total);
  });
  if (tty) std::fprintf(stderr, "\n");
  std::string log = sim::log_csv_header();
  log.reserve(r.rows.size() * 400);
  for (const auto& row : r.rows)
    sim::append_log_csv(row, &log);
  write_text(out / "log.csv", log);
  write_text(out / "follower.csv", follower::csv_header() + r.follower_csv);
  write_text(out / "result.json", sim::result_json(r));
  write_text(out / "table.csv", sim::table_csv(r));
  const std::string table =
      sim::format_table(s, "seed " + std::to_string(s.seed), {sim::cells_of(r)});
  write_text(out / "table.txt", table);
  if (!a.quiet) {
    std::cout << table;
    std::cout << "  log: " << (out / "log.csv").string() << "\n";
  }
}

std::vector<long> parse_seeds(const std::string& text) {
  const size_t dots = text.find("..");
  try {
    if (dots == std::string::npos) return {std::stol(text)};
    const long a = std::stol(text.substr(0, dots)), b = std::stol(text.substr(dots + 2));
    if (a < 0 || b < a || b - a > 10000) throw std::invalid_argument("range");
    std::vector<long> v;
    for (long s = a; s <= b; ++s)
      v.push_back(s);
    return v;
  } catch (const std::exception&) {
    throw Failure("--seeds '" + text + "': expected N or A..B (e.g. 1..10)", kUsageError);
  }
}

// Runs `tandem sim` children (one per seed), `jobs` at a time; returns their cells.
std::vector<sim::Cells> run_seeds(const SimArgs& a, const std::vector<long>& seeds,
                                  const std::vector<std::string>& extra, const fs::path& out) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<pid_t> running;
  size_t next = 0, done = 0;
  auto spawn = [&](long seed) {
    std::vector<std::string> args = {self,
                                     "sim",
                                     a.scenario,
                                     "--quiet",
                                     "--seed",
                                     std::to_string(seed),
                                     "--out",
                                     (out / ("seed-" + std::to_string(seed))).string(),
                                     "--leader-elf",
                                     a.leader_elf,
                                     "--scenario-dir",
                                     a.dir};
    for (const auto& s : a.set)
      args.insert(args.end(), {"--set", s});
    for (const auto& s : extra)
      args.insert(args.end(), {"--set", s});
    std::vector<char*> argv;
    for (auto& s : args)
      argv.push_back(s.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, self.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
      throw Failure("cannot start " + self);
    running.push_back(pid);
  };
  while (done < seeds.size()) {
    while (next < seeds.size() && running.size() < size_t(std::max(1, a.jobs)))
      spawn(seeds[next++]);
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    running.erase(std::remove(running.begin(), running.end(), pid), running.end());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw Failure("a seed's run failed (exit " + std::to_string(WEXITSTATUS(status)) + ")");
    ++done;
    std::fprintf(stderr, "\r  %zu / %zu seeds done", done, seeds.size());
  }
  std::fprintf(stderr, "\n");
  std::vector<sim::Cells> cells;
  for (long seed : seeds)
    cells.push_back(
        sim::cells_from_json(read_text(out / ("seed-" + std::to_string(seed)) / "result.json")));
  return cells;
}

void run_many(const SimArgs& a) {
  const std::vector<long> seeds =
      a.seeds.empty() ? std::vector<long>{std::max(0L, a.seed)} : parse_seeds(a.seeds);
  std::vector<std::string> values = {""};
  std::string key;
  if (!a.sweep.empty()) {
    const size_t eq = a.sweep.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == a.sweep.size())
      throw Failure("--sweep '" + a.sweep + "': expected key=v1,v2,...", kUsageError);
    key = a.sweep.substr(0, eq);
    values.clear();
    std::stringstream ss(a.sweep.substr(eq + 1));
    for (std::string v; std::getline(ss, v, ',');)
      values.push_back(v);
  }
  const sim::Scenario s0 = load(a, key.empty() ? std::vector<std::string>{}
                                               : std::vector<std::string>{key + "=" + values[0]});
  const fs::path out = a.out.empty() ? fs::path("sim-out") / (s0.name + "-seeds") : fs::path(a.out);
  fs::create_directories(out);
  for (const auto& v : values) {
    const std::vector<std::string> extra =
        key.empty() ? std::vector<std::string>{} : std::vector<std::string>{key + "=" + v};
    const sim::Scenario s = load(a, extra);  // validates before spawning
    const fs::path dir = key.empty() ? out : out / (key + "=" + v);
    const auto cells = run_seeds(a, seeds, extra, dir);
    const std::string label = std::to_string(seeds.size()) + " seed" +
                              (seeds.size() > 1 ? "s" : "") +
                              (key.empty() ? "" : ", " + key + "=" + v) + ", mean +- 95 %";
    const std::string table = sim::format_table(s, label, cells);
    std::cout << table << std::flush;
    write_text(dir / "aggregate.txt", table);
  }
}

}  // namespace

void add_sim(CLI::App& app, Context& ctx) {
  auto a = std::make_shared<SimArgs>();
  auto* cmd = app.add_subcommand(
      "sim", "Closed-loop simulation of leader and follower (docs/simulation.md)");
  cmd->add_option("scenario", a->scenario,
                  "pose, hover, line, circle, figure-eight, or a .yaml path")
      ->required();
  cmd->add_option("--seed", a->seed, "random seed (default: the scenario's)");
  cmd->add_option("--out", a->out, "output directory (default sim-out/<scenario>-seed<N>)");
  cmd->add_option("--set", a->set, "override a scenario key: key=value (repeatable)");
  cmd->add_option("--seeds", a->seeds, "run seeds A..B in child processes and aggregate");
  cmd->add_option("--jobs", a->jobs, "parallel child processes for --seeds");
  cmd->add_option("--sweep", a->sweep, "key=v1,v2,...: aggregate per value");
  cmd->add_option("--leader-elf", a->leader_elf, "leader firmware ELF");
  cmd->add_option("--scenario-dir", a->dir, "where scenario names are looked up");
  cmd->add_flag("--quiet", a->quiet, "no progress or table (files only)");
  cmd->callback([a, &ctx] {
    if (a->jobs < 1) throw Failure("--jobs must be >= 1", kUsageError);
    if (a->seeds.empty() && a->sweep.empty()) {
      run_one(*a);
    } else {
      run_many(*a);
    }
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
