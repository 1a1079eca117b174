// tandem deploy-follower: the follower program and its configuration onto the
// follower's ARM board over ssh/scp (docs/follower.md, deployment to the board).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "tandem/deploy/follower_deploy.hpp"
#include "tandem/imageio/file_bytes.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {

void step(const std::string& s) {
  std::cout << "deploy-follower: " << s << std::endl;
}

std::string joined(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv)
    s += (s.empty() ? "" : " ") +
         (a.find_first_of(" ;'\"$") == std::string::npos ? a : deploy::shell_quote(a));
  return s;
}

std::string last_line(const std::string& out) {
  std::string s = out;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
    s.pop_back();
  const size_t nl = s.rfind('\n');
  return nl == std::string::npos ? s : s.substr(nl + 1);
}

std::string checked_machine(deploy::FollowerDeployOptions& o) {
  std::vector<uint8_t> bytes;
  try {
    if (std::filesystem::is_directory(o.binary)) o.bundle = deploy::list_bundle(o.binary);
    bytes = imageio::read_file_bytes(deploy::program_file(o));
  } catch (const std::exception& e) {
    throw Failure(std::string(e.what()) + " (the follower program to install)", Exit::Usage);
  }
  const std::string m = deploy::elf_machine(bytes);
  if (m.empty())
    throw Failure(deploy::program_file(o) + ": not an ELF program (give the built follower)",
                  Exit::Usage);
  for (const auto& f : o.files) {
    if (!std::ifstream(f))
      throw Failure(f + ": cannot read (a file to install beside it)", Exit::Usage);
  }
  return m;
}

void run(deploy::FollowerDeployOptions& o, bool dry_run) {
  const std::string machine = checked_machine(o);
  const std::string where = o.user + "@" + o.host + ":" + std::to_string(o.port);
  auto exec = [&](const std::vector<std::string>& argv, const std::string& what) {
    step(what + ": " + joined(argv));
    if (dry_run) return std::string();
    const auto r = deploy::run_command(argv);
    if (r.status != 0)
      throw Failure(what + " on " + where + " failed (" + last_line(r.output) +
                    "); check --host/--port/--identity and that the board is up");
    return r.output;
  };
  if (dry_run) step("dry run: nothing is sent to " + where);
  const std::string uname =
      last_line(exec(deploy::ssh_command(o, deploy::probe_script(o)), "probe"));
  if (!dry_run && !deploy::machine_matches(machine, uname))
    throw Failure(deploy::program_file(o) + " is built for " + machine + " but " + o.host + " is " +
                  uname +
                  "; use the board's build (build/host/sub-armhf/bin/follower, or the IIDC "
                  "bundle build/host/sub-armhf/follower-iidc)");
  for (const auto& u : deploy::uploads(o))
    exec(deploy::scp_command(o, u), "upload " + u.local);
  exec(deploy::ssh_command(o, deploy::install_script(o)), "install");
  if (!dry_run)
    step("installed " + deploy::remote_program(o) + " on " + o.host + " (" + uname +
         "); run: " + deploy::remote_program(o) + " --camera iidc: --serial /dev/ttyO3 --config " +
         o.dir + "/follower.yaml --log run.csv");
}

}  // namespace

void add_deploy_follower(CLI::App& app, Context& ctx) {
  auto* verb = app.add_subcommand("deploy-follower",
                                  "Install the follower program on its ARM board over ssh/scp");
  static deploy::FollowerDeployOptions o;
  static bool dry_run = false;
  verb->add_option("binary", o.binary,
                   "The follower program (static armhf for the board) or the IIDC bundle "
                   "directory (build/host/sub-armhf/follower-iidc)")
      ->required();
  verb->add_option("files", o.files, "Files to install beside it (follower.yaml, ...)");
  verb->add_option("--host", o.host, "The board's host name or address")->required();
  verb->add_option("--user", o.user, "Login on the board")->capture_default_str();
  verb->add_option("--port", o.port, "ssh port")->capture_default_str();
  verb->add_option("--identity", o.identity, "ssh private key (default: ssh's own)");
  verb->add_option("--ssh-option", o.ssh_options, "Extra ssh -o NAME=VALUE (repeatable)");
  verb->add_option("--dir", o.dir, "Install directory on the board")->capture_default_str();
  verb->add_flag("--dry-run", dry_run, "Print every ssh/scp command, contact nothing");
  verb->callback([&ctx] {
    run(o, dry_run);
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
