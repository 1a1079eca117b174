// tandem deploy-follower: installs the follower program (and its configuration files) on
// the follower's ARM board over OpenSSH (ssh + scp, key authentication, batch mode):
//   1. ssh: uname -m, mkdir -p DIR  (refuses a binary built for another architecture)
//   2. scp: every file to DIR/<name>.tandem-upload (a bundle: the directory, in one scp -r,
//      to DIR/.tandem-upload)
//   3. ssh: rename each into place, chmod 755 the program, run `DIR/follower --help`
// The program is either one binary (the static build) or a bundle directory (the IIDC
// build: launcher `follower`, bin/follower, lib/...), installed as DIR/follower,
// DIR/bin/follower and DIR/lib/....
// The plan (argument vectors) is pure and tested; the runner spawns ssh/scp.
#pragma once

#include <stdint.h>

#include <string>
#include <utility>
#include <vector>

namespace tandem::deploy {

struct FollowerDeployOptions {
  std::string host;  // the board: name or address
  std::string user = "root";
  uint16_t port = 22;
  std::string identity;                  // -i KEY (empty: ssh's default keys)
  std::vector<std::string> ssh_options;  // extra -o NAME=VALUE
  std::string dir = "/home/root/tandem";
  std::string binary;               // the follower program, or a bundle directory
  std::vector<std::string> bundle;  // the bundle's files relative to it (empty: a program)
  std::vector<std::string> files;   // config files (follower.yaml, camera_info.yaml, ...)
  double connect_timeout_s = 10;
};

// A bundle's files (relative, sorted): `follower`, `bin/follower` and lib/*. Throws
// std::runtime_error naming what is missing when `dir` is not a bundle.
std::vector<std::string> list_bundle(const std::string& dir);
// The ELF program whose machine is checked: the binary, or the bundle's bin/follower.
std::string program_file(const FollowerDeployOptions& o);

// ELF machine of a binary: "arm", "x86_64", "aarch64", "i386", "other"; "" if not ELF.
std::string elf_machine(const std::vector<uint8_t>& head);
// Does a `uname -m` answer (armv7l, x86_64, ...) run binaries of that ELF machine?
bool machine_matches(const std::string& elf, const std::string& uname_m);

std::vector<std::string> ssh_command(const FollowerDeployOptions& o, const std::string& remote);

struct Upload {
  std::string local, remote_name;  // to DIR/<remote_name>
  bool directory = false;          // scp -r
};
std::vector<std::string> scp_command(const FollowerDeployOptions& o, const Upload& u);
// Every upload: the program first, as follower.tandem-upload (a bundle: its directory as
// .tandem-upload), then the other files as <name>.tandem-upload.
std::vector<Upload> uploads(const FollowerDeployOptions& o);
// Shell text run on the board in steps 1 and 3.
std::string probe_script(const FollowerDeployOptions& o);
std::string install_script(const FollowerDeployOptions& o);
std::string remote_program(const FollowerDeployOptions& o);  // DIR/follower

// Quotes `s` for a POSIX shell ('...'); the drone deployment's (deploy_plan.hpp).
std::string shell_quote(const std::string& s);

struct CommandResult {
  int status = -1;     // exit status, -1 if it could not run or was killed
  std::string output;  // stdout and stderr
};
// Runs argv (PATH lookup) to completion, stdin from /dev/null.
CommandResult run_command(const std::vector<std::string>& argv);

}  // namespace tandem::deploy
