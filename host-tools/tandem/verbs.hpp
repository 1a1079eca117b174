// The `tandem` command line: one program, git-style verbs. Each verb lives in its own
// verb_<name>.cpp and registers a CLI11 subcommand; to add one, declare it here, list
// it in kVerbs in main.cpp and add the file to CMakeLists.txt.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace tandem::cli {

struct Context {
  int exit_code = 0;
};

// A user-facing failure: main prints "tandem <verb>: <message>" and exits with `code`.
struct Failure : std::runtime_error {
  Failure(const std::string& message, int code_ = 1) : std::runtime_error(message), code(code_) {}
  int code;
};

using AddVerb = void (*)(CLI::App& app, Context& ctx);

void add_protocol(CLI::App& app, Context& ctx);
void add_avr_run(CLI::App& app, Context& ctx);
void add_drone_sim(CLI::App& app, Context& ctx);
void add_navdump(CLI::App& app, Context& ctx);
void add_send(CLI::App& app, Context& ctx);
void add_monitor(CLI::App& app, Context& ctx);
void add_deploy(CLI::App& app, Context& ctx);
void add_flash(CLI::App& app, Context& ctx);
void add_param(CLI::App& app, Context& ctx);
void add_render(CLI::App& app, Context& ctx);
void add_detect(CLI::App& app, Context& ctx);
void add_calibrate_color(CLI::App& app, Context& ctx);
void add_pose(CLI::App& app, Context& ctx);
void add_bench(CLI::App& app, Context& ctx);
void add_sim(CLI::App& app, Context& ctx);

}  // namespace tandem::cli
