#include "tandem/deploy/follower_deploy.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "tandem/deploy/deploy_plan.hpp"

extern char** environ;

namespace tandem::deploy {

namespace {
std::string base_name(const std::string& p) {
  const size_t s = p.rfind('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}
std::vector<std::string> common_options(const FollowerDeployOptions& o) {
  std::vector<std::string> a = {"-o", "BatchMode=yes", "-o",
                                "ConnectTimeout=" + std::to_string(int(o.connect_timeout_s))};
  if (!o.identity.empty()) a.insert(a.end(), {"-i", o.identity});
  for (const auto& opt : o.ssh_options)
    a.insert(a.end(), {"-o", opt});
  return a;
}
}  // namespace

std::vector<std::string> list_bundle(const std::string& dir) {
  namespace fs = std::filesystem;
  for (const char* must : {"follower", "bin/follower", "lib"}) {
    if (!fs::exists(fs::path(dir) / must))
      throw std::runtime_error(dir + ": a directory but not a follower bundle (no " + must +
                               "; give the built bundle, e.g. build/host/sub-armhf/follower-iidc)");
  }
  std::vector<std::string> files = {"follower", "bin/follower"};
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "lib"))
    if (e.is_regular_file()) files.push_back("lib/" + e.path().filename().string());
  std::sort(files.begin() + 2, files.end());
  return files;
}

std::string program_file(const FollowerDeployOptions& o) {
  return o.bundle.empty() ? o.binary : o.binary + "/bin/follower";
}

std::string elf_machine(const std::vector<uint8_t>& h) {
  if (h.size() < 20 || h[0] != 0x7f || h[1] != 'E' || h[2] != 'L' || h[3] != 'F') return "";
  const bool little = h[5] == 1;
  const unsigned m = little ? unsigned(h[18] | (h[19] << 8)) : unsigned((h[18] << 8) | h[19]);
  switch (m) {
    case 3:
      return "i386";
    case 40:
      return "arm";
    case 62:
      return "x86_64";
    case 183:
      return "aarch64";
    default:
      return "other";
  }
}

bool machine_matches(const std::string& elf, const std::string& u) {
  if (elf == "arm") return u.rfind("arm", 0) == 0 || u == "aarch64";  // armv7l, armv8l, ...
  if (elf == "x86_64") return u == "x86_64";
  if (elf == "i386") return u == "i386" || u == "i686" || u == "x86_64";
  return elf == u;
}

std::string remote_program(const FollowerDeployOptions& o) {
  return o.dir + "/follower";
}

std::vector<std::string> ssh_command(const FollowerDeployOptions& o, const std::string& remote) {
  std::vector<std::string> a = {"ssh"};
  const auto c = common_options(o);
  a.insert(a.end(), c.begin(), c.end());
  a.insert(a.end(), {"-p", std::to_string(o.port), "-l", o.user, o.host, remote});
  return a;
}

std::vector<Upload> uploads(const FollowerDeployOptions& o) {
  std::vector<Upload> u;
  if (o.bundle.empty()) {
    u.push_back({o.binary, "follower.tandem-upload"});
  } else {
    u.push_back({o.binary, ".tandem-upload", true});
  }
  for (const auto& f : o.files)
    u.push_back({f, base_name(f) + ".tandem-upload"});
  return u;
}

std::vector<std::string> scp_command(const FollowerDeployOptions& o, const Upload& u) {
  // scp -O: the classic protocol, which also works with BusyBox/dropbear boards.
  std::vector<std::string> a = {"scp", "-q", "-O"};
  if (u.directory) a.push_back("-r");
  const auto c = common_options(o);
  a.insert(a.end(), c.begin(), c.end());
  a.insert(a.end(), {"-P", std::to_string(o.port)});
  a.push_back(u.local);
  a.push_back(o.user + "@" + o.host + ":" + o.dir + "/" + u.remote_name);
  return a;
}

std::string probe_script(const FollowerDeployOptions& o) {
  const std::string d = shell_quote(o.dir);
  if (o.bundle.empty()) return "uname -m && mkdir -p " + d;
  // scp -r creates .tandem-upload afresh only if it is not there.
  return "uname -m && mkdir -p " + shell_quote(o.dir + "/bin") + " " + shell_quote(o.dir + "/lib") +
         " && rm -rf " + shell_quote(o.dir + "/.tandem-upload");
}

std::string install_script(const FollowerDeployOptions& o) {
  // Uploaded as NAME (a running follower keeps its old inode) and checked by running it.
  std::string s = "set -e; cd " + shell_quote(o.dir) + "; ";
  if (o.bundle.empty()) s += "mv -f follower.tandem-upload follower; chmod 755 follower; ";
  for (const auto& f : o.bundle) {
    const std::string n = shell_quote(f);
    s += "mv -f " + shell_quote(".tandem-upload/" + f) + " " + n + "; chmod 755 " + n + "; ";
  }
  if (!o.bundle.empty()) s += "rm -rf .tandem-upload; ";
  for (const auto& f : o.files) {
    const std::string n = shell_quote(base_name(f));
    s += "mv -f " + shell_quote(base_name(f) + ".tandem-upload") + " " + n + "; ";
  }
  s += "./follower --help >/dev/null";
  return s;
}

CommandResult run_command(const std::vector<std::string>& argv) {
  CommandResult r;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return r;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
  std::vector<char*> args;
  for (const auto& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    r.output = "cannot run " + argv[0] + ": " + std::strerror(rc);
    return r;
  }
  char buf[4096];
  ssize_t n;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) r.output.append(buf, size_t(n));
  ::close(fds[0]);
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace tandem::deploy
