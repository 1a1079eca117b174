// tandem replay-log: position, error and Command plots of a follower CSV log as a PNG,
// drawn by scripts/plot-follower-log (matplotlib, Debian's python3-matplotlib).
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <iostream>

#include "data_root.hpp"
#include "verbs.hpp"

extern char** environ;

namespace tandem::cli {

void add_replay_log(CLI::App& app, Context& ctx) {
  auto* verb =
      app.add_subcommand("replay-log", "Plot a follower CSV log (position, error, commands)");
  static std::string log, png;
  verb->add_option("log", log, "The follower's --log CSV")->required();
  verb->add_option("--png", png, "Output PNG")->required();
  verb->callback([&ctx] {
    const std::string script = data_root() + "/scripts/plot-follower-log";
    if (!std::filesystem::exists(script))
      throw Failure(script + ": missing (a source checkout)", Exit::Usage);
    // Debian's interpreter, which python3-matplotlib is installed for (a python3 earlier
    // on PATH, e.g. pyenv's, may not have it).
    const char* python =
        std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    std::vector<char*> argv = {const_cast<char*>(python), const_cast<char*>(script.c_str()),
                               const_cast<char*>(log.c_str()), const_cast<char*>(png.c_str()),
                               nullptr};
    pid_t pid = -1;
    if (::posix_spawnp(&pid, python, nullptr, nullptr, argv.data(), environ) != 0)
      throw Failure("cannot run python3 (install python3-matplotlib)");
    int st = 0;
    ::waitpid(pid, &st, 0);
    const int rc = WIFEXITED(st) ? WEXITSTATUS(st) : 1;
    if (rc != 0)
      throw Failure("plotting " + log + " failed (see above)",
                    rc == 2 ? Exit::Usage : Exit::Failed);
    std::cout << "tandem replay-log: wrote " << png << std::endl;
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
