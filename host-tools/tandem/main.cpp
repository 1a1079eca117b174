// tandem: the one host CLI. See verbs.hpp for how verbs are added.
#include <iostream>

#include "verbs.hpp"

namespace {
using tandem::cli::Exit;
int exit_code(Exit e) {
  return static_cast<int>(e);
}

// In the order `tandem --help` lists them; one verb per line.
// clang-format off
constexpr tandem::cli::AddVerb kVerbs[] = {
    tandem::cli::add_protocol,
    tandem::cli::add_avr_run,
    tandem::cli::add_drone_sim,
    tandem::cli::add_navdump,
    tandem::cli::add_send,
    tandem::cli::add_monitor,
    tandem::cli::add_deploy,
    tandem::cli::add_deploy_follower,
    tandem::cli::add_replay_log,
    tandem::cli::add_flash,
    tandem::cli::add_param,
    tandem::cli::add_render,
    tandem::cli::add_detect,
    tandem::cli::add_calibrate_color,
    tandem::cli::add_pose,
    tandem::cli::add_sim,
    tandem::cli::add_sitl,
    tandem::cli::add_bench,
};
// clang-format on
}  // namespace

std::string tandem::cli::exit_table() {
  std::string t = "Exit codes:";
#define TANDEM_X_EXIT_LINE(name, code, doc) t += "\n  " #code "  " doc;
  TANDEM_CLI_EXITS(TANDEM_X_EXIT_LINE)
#undef TANDEM_X_EXIT_LINE
  return t;
}

// "tandem 0.1.0 (git 39ea8d3-dirty)": the CMake project version, and git describe of the
// tree it was configured from, when there was one.
static std::string version_line() {
  const std::string git = TANDEM_GIT_DESCRIBE;
  return std::string("tandem ") + TANDEM_VERSION + (git.empty() ? "" : " (git " + git + ")");
}

int main(int argc, char** argv) {
  CLI::App app{
      "tandem: one quadrotor follows another using onboard vision (host tools and simulation)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every verb");
  app.set_version_flag("--version", version_line(), "Print the version and exit");
  app.footer(tandem::cli::exit_table());
  tandem::cli::Context ctx;
  for (auto add : kVerbs)
    add(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that exit 0; every real usage error exits 2, as
    // the verbs' own usage failures do (CLI11's own codes are 100+).
    return app.exit(e) == 0 ? exit_code(Exit::Ok) : exit_code(Exit::Usage);
  } catch (const tandem::cli::Failure& e) {
    const auto* verb = app.get_subcommands().empty() ? nullptr : app.get_subcommands().front();
    std::cerr << "tandem" << (verb ? " " + verb->get_name() : std::string()) << ": " << e.what()
              << "\n";
    return exit_code(e.code);
  } catch (const std::exception& e) {
    const auto* verb = app.get_subcommands().empty() ? nullptr : app.get_subcommands().front();
    std::cerr << "tandem" << (verb ? " " + verb->get_name() : std::string()) << ": " << e.what()
              << "\n";
    return exit_code(Exit::Failed);
  }
  return exit_code(ctx.exit_code);
}
