// The `tandem` command line: one program, git-style verbs. Each verb lives in its own
// verb_<name>.cpp and registers a CLI11 subcommand; to add one, declare it here, list
// it in kVerbs in main.cpp and add the file to CMakeLists.txt.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace tandem::cli {

// Every exit code of `tandem`, listed by `tandem --help` (kExitTable).
#define TANDEM_CLI_EXITS(X)                                                                      \
  X(Ok, 0, "done (avr-run: the firmware's verdict PASS)")                                        \
  X(Failed, 1, "the work failed: a device, peer, file or request failed (avr-run: FAIL)")        \
  X(Usage, 2, "bad arguments, options or input: nothing was done (the reason on stderr)")        \
  X(Incompatible, 3, "param: the firmware's parameter table is not this tool's; avr-run: crash") \
  X(Timeout, 4, "avr-run: no verdict within --max-seconds of simulated time")                    \
  X(NoVerdict, 5, "avr-run: the firmware stopped without a verdict")

#define TANDEM_X_EXIT(name, code, doc) name = code,
enum class Exit : int { TANDEM_CLI_EXITS(TANDEM_X_EXIT) };
#undef TANDEM_X_EXIT
// "Exit codes:" and one line per code, for the help footer.
std::string exit_table();

struct Context {
  Exit exit_code = Exit::Ok;
};

// A user-facing failure: main prints "tandem <verb>: <message>" and exits with `code`.
struct Failure : std::runtime_error {
  Failure(const std::string& message, Exit code_ = Exit::Failed)
      : std::runtime_error(message), code(code_) {}
  Exit code;
};

using AddVerb = void (*)(CLI::App& app, Context& ctx);

void add_protocol(CLI::App& app, Context& ctx);
void add_avr_run(CLI::App& app, Context& ctx);
void add_drone_sim(CLI::App& app, Context& ctx);
void add_navdump(CLI::App& app, Context& ctx);
void add_send(CLI::App& app, Context& ctx);
void add_monitor(CLI::App& app, Context& ctx);
void add_deploy(CLI::App& app, Context& ctx);
void add_deploy_follower(CLI::App& app, Context& ctx);
void add_replay_log(CLI::App& app, Context& ctx);
void add_flash(CLI::App& app, Context& ctx);
void add_param(CLI::App& app, Context& ctx);
void add_render(CLI::App& app, Context& ctx);
void add_detect(CLI::App& app, Context& ctx);
void add_calibrate_color(CLI::App& app, Context& ctx);
void add_pose(CLI::App& app, Context& ctx);
void add_bench(CLI::App& app, Context& ctx);
void add_sim(CLI::App& app, Context& ctx);
void add_sitl(CLI::App& app, Context& ctx);

}  // namespace tandem::cli
