// tandem bench: run the benchmark programs (bench_<name>, built by `make bench` or
// `cmake --build --preset host --target bench`) that sit beside this executable, so that
// `tandem bench vision` is the same as build/host/bin/bench_vision. Figures go to stdout.
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <vector>

#include "verbs.hpp"

extern char** environ;

namespace tandem::cli {

namespace {

namespace fs = std::filesystem;

fs::path bench_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Failure("cannot find the tandem executable (/proc/self/exe): " + ec.message());
  return self.parent_path();
}

// Names (without "bench_") of the benchmark programs present, sorted.
std::vector<std::string> available(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("bench_", 0) == 0 && e.is_regular_file() &&
        (e.status().permissions() & fs::perms::owner_exec) != fs::perms::none) {
      names.push_back(f.substr(6));
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Runs `program args...` with this process's stdout and stderr; returns its exit status.
int run_program(const std::string& program, const std::vector<std::string>& args) {
  std::vector<std::string> store{program};
  store.insert(store.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : store)
    argv.push_back(s.data());
  argv.push_back(nullptr);
  std::cout.flush();
  pid_t pid = 0;
  if (posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw Failure(program + ": cannot start");
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Failure(program + ": waitpid failed");
  }
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

}  // namespace

void add_bench(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand("bench",
                                  "Run benchmark programs and print their figures: tandem bench "
                                  "[NAME [ARGS...]] (vision, p3p, ...)");
  static bool list = false;
  verb->add_flag("--list", list, "List the benchmark programs that are built");
  // `tandem bench NAME ARGS...`: everything from the first positional on is ours to split
  // (NAME, then the program's own options, which CLI11 must not parse).
  verb->prefix_command();
  verb->footer(
      "Usage: tandem bench [--list] [NAME [ARGS...]]   no NAME: every benchmark that is built");
  verb->callback([&ctx, verb] {
    std::vector<std::string> names, args;
    std::vector<std::string> rest = verb->remaining();
    if (!rest.empty()) {
      if (rest.front().rfind("-", 0) == 0)
        throw Failure(
            "unknown option '" + rest.front() + "' (tandem bench [--list] [NAME [ARGS...]])",
            Exit::Usage);
      names.push_back(rest.front());
      args.assign(rest.begin() + 1, rest.end());
    }
    const fs::path dir = bench_dir();
    const std::vector<std::string> have = available(dir);
    const std::string hint =
        "build them with: make bench, or cmake --build --preset host --target bench";
    if (list) {
      if (have.empty())
        std::cerr << "tandem bench: none built in " << dir.string() << "; " << hint << "\n";
      for (const auto& n : have)
        std::cout << n << "\n";
      return;
    }
    std::vector<std::string> run = names.empty() ? have : names;
    if (run.empty())
      throw Failure("no benchmark programs in " + dir.string() + "; " + hint, Exit::Usage);
    for (const auto& n : run) {
      if (std::find(have.begin(), have.end(), n) == have.end()) {
        std::string known;
        for (const auto& h : have)
          known += (known.empty() ? "" : ", ") + h;
        throw Failure("no benchmark '" + n + "' in " + dir.string() +
                          " (built: " + (known.empty() ? "none" : known) + "); " + hint,
                      Exit::Usage);
      }
    }
    int failed = 0;
    for (const auto& n : run) {
      if (run.size() > 1) std::cout << "==== " << n << " ====\n";
      const int rc = run_program((dir / ("bench_" + n)).string(), args);
      if (rc != 0) {
        std::cerr << "tandem bench: " << n << " exited with status " << rc << "\n";
        ++failed;
      }
    }
    ctx.exit_code = failed ? Exit::Failed : Exit::Ok;
  });
}

}  // namespace tandem::cli
