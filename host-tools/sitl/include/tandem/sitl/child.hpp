// A child process of the SITL supervisor: its own process group (Ctrl-C reaches only
// the supervisor, which stops the children in order), PR_SET_PDEATHSIG SIGKILL (a
// supervisor that dies, even by SIGKILL, takes the children with it), stdout and stderr
// appended to its log, stdin a pipe or /dev/null. CPU time summed over restarts.
#pragma once

#include <sys/types.h>

#include <string>

#include "tandem/sitl/plan.hpp"

namespace tandem::sitl {

class Child {
 public:
  explicit Child(ProcessSpec spec, bool stdin_pipe = false)
      : spec_(std::move(spec)), stdin_pipe_(stdin_pipe) {}
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // Throws std::runtime_error naming the program if it cannot be started.
  void start();
  // Reaps the child if it has exited; true while it runs.
  bool running();
  // Sends `sig` to the child's process group.
  void signal(int sig);
  // SIGTERM, then SIGKILL after `grace_s`; reaps it.
  void stop(double grace_s);
  // Writes a line to its stdin (a stdin_pipe child); false if the pipe is gone.
  bool say(const std::string& line);

  const ProcessSpec& spec() const { return spec_; }
  const std::string& name() const { return spec_.name; }
  pid_t pid() const { return pid_; }
  int starts() const { return starts_; }
  // "exit 0", "signal 9": the last exit.
  const std::string& last_exit() const { return last_exit_; }
  // User + system CPU seconds of all its runs (a running child: as of now).
  double cpu_s() const;
  double wall_s() const;  // seconds it has been running, over all runs

 private:
  void reaped(int status, double cpu_s);
  ProcessSpec spec_;
  bool stdin_pipe_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int starts_ = 0;
  double cpu_done_s_ = 0, wall_done_s_ = 0, started_at_s_ = 0;
  std::string last_exit_;
};

// CPU seconds (user + system) of a live process from /proc/PID/stat; 0 if unreadable.
double proc_cpu_s(pid_t pid);
double monotonic_s();

}  // namespace tandem::sitl
