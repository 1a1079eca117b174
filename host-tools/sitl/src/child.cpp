#include "tandem/sitl/child.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace tandem::sitl {

double monotonic_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

double proc_cpu_s(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = text.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return 0;
  std::istringstream f(text.substr(close + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && f >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  return (utime + stime) / double(::sysconf(_SC_CLK_TCK));
}

Child::~Child() {
  stop(1.0);
}

void Child::start() {
  if (pid_ > 0) return;
  int in_pipe[2] = {-1, -1};
  if (stdin_pipe_ && ::pipe2(in_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error(spec_.name + ": pipe: " + std::strerror(errno));
  std::vector<char*> argv;
  for (auto& a : spec_.argv)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(spec_.name + ": fork: " + std::strerror(errno));
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the supervisor died before the prctl
    const int log = ::open(spec_.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    const int in = stdin_pipe_ ? in_pipe[0] : ::open("/dev/null", O_RDONLY);
    if (log < 0 || in < 0) ::_exit(127);
    ::dup2(in, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ::signal(SIGPIPE, SIG_DFL);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::execvp(argv[0], argv.data());
    std::fprintf(stderr, "tandem sitl: cannot run %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here: no race with signal() right after start()
  if (stdin_pipe_) {
    ::close(in_pipe[0]);
    if (stdin_fd_ >= 0) ::close(stdin_fd_);
    stdin_fd_ = in_pipe[1];
  }
  pid_ = pid;
  ++starts_;
  // Every pid of the run, for the tests that check nothing is left behind.
  const std::string dir = spec_.log.substr(0, spec_.log.rfind('/') + 1);
  std::ofstream(dir + "pids.txt", std::ios::app) << spec_.name << ' ' << pid << '\n';
  started_at_s_ = monotonic_s();
}

void Child::reaped(int status, double cpu_s) {
  last_exit_ = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                 : "signal " + std::to_string(WTERMSIG(status));
  cpu_done_s_ += cpu_s;
  wall_done_s_ += monotonic_s() - started_at_s_;
  pid_ = -1;
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
}

bool Child::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  rusage ru{};
  if (::wait4(pid_, &status, WNOHANG, &ru) != pid_) return true;
  reaped(status, double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                     double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6);
  return false;
}

void Child::signal(int sig) {
  if (pid_ > 0) ::kill(-pid_, sig);
}

void Child::stop(double grace_s) {
  if (!running()) return;
  signal(SIGTERM);
  const double end = monotonic_s() + grace_s;
  while (running() && monotonic_s() < end)
    ::usleep(10000);  // the supervisor's own shutdown, not a test wait
  if (!running()) return;
  signal(SIGKILL);
  while (running())
    ::usleep(1000);
}

bool Child::say(const std::string& line) {
  if (stdin_fd_ < 0) return false;
  return ::write(stdin_fd_, line.data(), line.size()) == ssize_t(line.size());
}

double Child::cpu_s() const {
  return cpu_done_s_ + (pid_ > 0 ? proc_cpu_s(pid_) : 0);
}

double Child::wall_s() const {
  return wall_done_s_ + (pid_ > 0 ? monotonic_s() - started_at_s_ : 0);
}

}  // namespace tandem::sitl
