// tandem deploy-follower against a real OpenSSH server started by the test on
// 127.0.0.1 (a free port, a generated host key and user key, this user's account):
// the program and a config file land in the install directory, executable, and the
// program ran there; errors name the host or file and exit 1 / 2.
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>

#include "../support/process.hpp"
#include "tandem/deploy/follower_deploy.hpp"

using namespace tandem;
using test::Process;
using test::TempDir;

namespace {

uint16_t free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(s);
  return ntohs(a.sin_port);
}

struct SshStandIn {
  TempDir tmp{"sshd"};
  std::string dir = tmp.path;
  uint16_t port = free_port();
  std::unique_ptr<Process> sshd;
  std::string user = ::getpwuid(::getuid())->pw_name;

  SshStandIn() {
    for (const char* k : {"host_key", "user_key"})
      REQUIRE(
          test::run_command({"ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", dir + "/" + k},
                            nullptr, 30) == 0);
    std::filesystem::copy_file(dir + "/user_key.pub", dir + "/authorized_keys");
    ::mkdir("/run/sshd", 0755);  // sshd's privilege-separation directory
    std::ofstream(dir + "/sshd_config")
        << "ListenAddress 127.0.0.1\nPort " << port << "\nHostKey " << dir
        << "/host_key\nAuthorizedKeysFile " << dir
        << "/authorized_keys\nPasswordAuthentication no\nKbdInteractiveAuthentication no\n"
        << "UsePAM no\nStrictModes no\nPermitRootLogin prohibit-password\nPidFile " << dir
        << "/sshd.pid\nSubsystem sftp internal-sftp\n";
    sshd = std::make_unique<Process>(
        std::vector<std::string>{"/usr/sbin/sshd", "-D", "-e", "-f", dir + "/sshd_config"},
        dir + "/sshd.log");
    REQUIRE(!sshd->wait_for_line("listening on 127.0.0.1 port", 10).empty());
  }
  std::string args(const std::string& install_dir) const {
    return "--host 127.0.0.1 --port " + std::to_string(port) + " --user " + user + " --identity " +
           dir + "/user_key --ssh-option StrictHostKeyChecking=no" +
           " --ssh-option UserKnownHostsFile=" + dir + "/known_hosts --dir " + install_dir;
  }
};

int run(const std::string& args, std::string* out) {
  std::vector<std::string> argv = {TANDEM_CLI_BIN, "deploy-follower"};
  std::istringstream in(args);
  std::string w;
  while (in >> w)
    argv.push_back(w);
  return test::run_command(argv, out, 120);
}

}  // namespace

TEST_CASE("deploy-follower installs the program and its config over ssh", "[deploy]") {
  SshStandIn ssh;
  const std::string board = ssh.dir + "/board/tandem";
  const std::string conf = ssh.dir + "/follower.yaml";
  std::ofstream(conf) << "# a config file\n";
  std::string out;
  REQUIRE(run(ssh.args(board) + " " + TANDEM_FOLLOWER_BIN + " " + conf, &out) == 0);
  CAPTURE(out, ssh.sshd->log());
  CHECK(out.find("deploy-follower: installed " + board + "/follower on 127.0.0.1") !=
        std::string::npos);
  struct stat st {};
  REQUIRE(::stat((board + "/follower").c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0755);
  CHECK(test::read_text(board + "/follower") == test::read_text(TANDEM_FOLLOWER_BIN));
  CHECK(test::read_text(board + "/follower.yaml") == "# a config file\n");
  CHECK_FALSE(std::filesystem::exists(board + "/follower.tandem-upload"));

  // Again over a running install: replaced in place.
  REQUIRE(run(ssh.args(board) + " " + TANDEM_FOLLOWER_BIN, &out) == 0);
}

TEST_CASE("deploy-follower refuses a wrong binary, a missing file and an absent board",
          "[deploy]") {
  SshStandIn ssh;
  const std::string board = ssh.dir + "/board";
  std::string out;
  CHECK(run(ssh.args(board) + " " + ssh.dir + "/nope", &out) == 2);
  CHECK(out.find("nope: cannot open for reading (the follower program to install)") !=
        std::string::npos);
  CHECK(run(ssh.args(board) + " " + ssh.dir + "/sshd_config", &out) == 2);
  CHECK(out.find("sshd_config: not an ELF program") != std::string::npos);
  CHECK(run(ssh.args(board) + " " + TANDEM_FOLLOWER_BIN + " " + ssh.dir + "/missing.yaml", &out) ==
        2);
  CHECK(out.find("missing.yaml: cannot read") != std::string::npos);
  // An ARM binary to this x86-64 "board".
  std::vector<uint8_t> arm(64, 0);
  const uint8_t head[] = {0x7f, 'E', 'L', 'F', 1, 1, 1};
  std::copy(std::begin(head), std::end(head), arm.begin());
  arm[18] = 40;
  std::ofstream(ssh.dir + "/follower_arm", std::ios::binary)
      .write(reinterpret_cast<const char*>(arm.data()), long(arm.size()));
  CHECK(run(ssh.args(board) + " " + ssh.dir + "/follower_arm", &out) == 1);
  CHECK(out.find("is built for arm but 127.0.0.1 is x86_64") != std::string::npos);
  // Nobody listening.
  const std::string no_board = "--host 127.0.0.1 --port " + std::to_string(free_port()) +
                               " --identity " + ssh.dir + "/user_key " + TANDEM_FOLLOWER_BIN;
  CHECK(run(no_board, &out) == 1);
  CHECK(out.find("probe on root@127.0.0.1:") != std::string::npos);
  CHECK(out.find("Connection refused") != std::string::npos);
  // Dry run: every command printed, nothing contacted.
  CHECK(run("--dry-run --host board.invalid " + std::string(TANDEM_FOLLOWER_BIN), &out) == 0);
  CHECK(out.find("dry run: nothing is sent to root@board.invalid:22") != std::string::npos);
  CHECK(out.find("scp -q -O -o BatchMode=yes") != std::string::npos);
}

TEST_CASE("deploy-follower plan: ELF machines and quoting", "[deploy]") {
  CHECK(deploy::machine_matches("arm", "armv7l"));
  CHECK_FALSE(deploy::machine_matches("arm", "x86_64"));
  CHECK(deploy::shell_quote("a'b") == "'a'\\''b'");
  deploy::FollowerDeployOptions o;
  o.dir = "/home/root/my dir";
  o.files = {"cfg/follower.yaml"};
  CHECK(deploy::install_script(o) ==
        "set -e; cd '/home/root/my dir'; mv -f follower.tandem-upload follower; chmod 755 "
        "follower; mv -f 'follower.yaml.tandem-upload' 'follower.yaml'; ./follower --help "
        ">/dev/null");
}

TEST_CASE("deploy-follower installs a bundle: launcher, bin/follower, lib/, and runs it",
          "[deploy]") {
  SshStandIn ssh;
  const std::string board = ssh.dir + "/board/tandem";
  const std::string bundle = TANDEM_FOLLOWER_BUNDLE;
  std::string out;
  REQUIRE(run(ssh.args(board) + " " + bundle, &out) == 0);
  CAPTURE(out, ssh.sshd->log());
  const std::vector<std::string> files = deploy::list_bundle(bundle);
  REQUIRE(files.size() > 3);  // follower, bin/follower, the loader, libc, ...
  for (const auto& f : files) {
    CAPTURE(f);
    struct stat st {};
    REQUIRE(::stat((board + "/" + f).c_str(), &st) == 0);
    CHECK((st.st_mode & 0777) == 0755);
    CHECK(test::read_text(board + "/" + f) == test::read_text(bundle + "/" + f));
  }
  CHECK_FALSE(std::filesystem::exists(board + "/.tandem-upload"));
  CHECK(std::filesystem::exists(board + "/lib/libc.so.6"));
  // The installed launcher runs the program with the bundle's own loader and libraries.
  std::string help;
  REQUIRE(test::run_command({board + "/follower", "--help"}, &help, 30) == 0);
  CHECK(help.find("usage: follower --camera URI") != std::string::npos);
  CHECK(out.find("deploy-follower: installed " + board + "/follower on 127.0.0.1") !=
        std::string::npos);
}

TEST_CASE("deploy-follower refuses an ARM bundle on an x86-64 board and a non-bundle directory",
          "[deploy]") {
  SshStandIn ssh;
  const std::string board = ssh.dir + "/board";
  const std::string b = ssh.dir + "/arm-bundle";
  std::filesystem::create_directories(b + "/bin");
  std::string out;
  CHECK(run(ssh.args(board) + " " + b, &out) == 2);
  CHECK(out.find("arm-bundle: a directory but not a follower bundle (no follower;") !=
        std::string::npos);
  std::filesystem::create_directories(b + "/lib");
  std::ofstream(b + "/follower") << "#!/bin/sh\n";
  std::ofstream(b + "/lib/libc.so.6") << "x";
  std::vector<uint8_t> arm(64, 0);
  const uint8_t head[] = {0x7f, 'E', 'L', 'F', 1, 1, 1};
  std::copy(std::begin(head), std::end(head), arm.begin());
  arm[18] = 40;
  std::ofstream(b + "/bin/follower", std::ios::binary)
      .write(reinterpret_cast<const char*>(arm.data()), long(arm.size()));
  CHECK(run(ssh.args(board) + " " + b, &out) == 1);
  CHECK(out.find("arm-bundle/bin/follower is built for arm but 127.0.0.1 is x86_64") !=
        std::string::npos);
  CHECK(out.find("follower-iidc") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(board + "/bin/follower"));
}

TEST_CASE("deploy-follower plan for a bundle", "[deploy]") {
  deploy::FollowerDeployOptions o;
  o.dir = "/opt/t";
  o.binary = "b";
  o.bundle = {"follower", "bin/follower", "lib/libc.so.6"};
  CHECK(deploy::probe_script(o) ==
        "uname -m && mkdir -p '/opt/t/bin' '/opt/t/lib' && rm -rf '/opt/t/.tandem-upload'");
  CHECK(deploy::install_script(o) ==
        "set -e; cd '/opt/t'; mv -f '.tandem-upload/follower' 'follower'; chmod 755 'follower'; "
        "mv -f '.tandem-upload/bin/follower' 'bin/follower'; chmod 755 'bin/follower'; mv -f "
        "'.tandem-upload/lib/libc.so.6' 'lib/libc.so.6'; chmod 755 'lib/libc.so.6'; rm -rf "
        ".tandem-upload; ./follower --help >/dev/null");
  const auto u = deploy::uploads(o);
  REQUIRE(u.size() == 1);  // the whole bundle in one scp -r
  CHECK(u[0].local == "b");
  CHECK(u[0].remote_name == ".tandem-upload");
  CHECK(deploy::scp_command(o, u[0])[3] == "-r");
  CHECK(deploy::program_file(o) == "b/bin/follower");
}
