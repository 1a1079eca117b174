// Test support: child processes with stderr (and stdout) captured to files, for the
// real-process tests (emulator, drone-proxy, FTP/telnet stand-ins). Waiting is always on
// a condition with a deadline, never a fixed sleep.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace tandem::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Polls `condition` every 10 ms until it holds or `timeout_s` passes.
inline bool wait_until(const std::function<bool()>& condition, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

inline std::string temp_dir(const std::string& tag) {
  const char* base = std::getenv("TMPDIR");
  std::string t = std::string(base && *base ? base : "/tmp") + "/tandem-" + tag + "-XXXXXX";
  if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
  return t;
}

// Removes a temporary directory tree when it goes out of scope.
struct TempDir {
  explicit TempDir(const std::string& tag) : path(temp_dir(tag)) {}
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path;
};

class Process {
 public:
  // Starts argv[0] (PATH lookup) with stdout and stderr appended to `log_path`.
  Process(const std::vector<std::string>& argv, const std::string& log_path,
          const std::vector<std::string>& extra_env = {})
      : log_(log_path), name_(argv.at(0)) {
    std::vector<char*> args;
    for (const auto& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::vector<std::string> env_store;
    for (char** e = environ; *e; ++e)
      env_store.emplace_back(*e);
    for (const auto& e : extra_env)
      env_store.push_back(e);
    std::vector<char*> env;
    for (auto& e : env_store)
      env.push_back(e.data());
    env.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    const int rc = posix_spawnp(&pid_, args[0], &fa, nullptr, args.data(), env.data());
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + name_);
  }
  ~Process() { stop(); }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  // SIGTERM, then SIGKILL after 3 s; returns the exit status (or -signal).
  int stop() {
    if (pid_ <= 0) return status_;
    ::kill(pid_, SIGTERM);
    if (!wait_exit(3.0)) {
      ::kill(pid_, SIGKILL);
      wait_exit(5.0);
    }
    return status_;
  }
  bool wait_exit(double timeout_s) {
    if (pid_ <= 0) return true;
    const bool done = wait_until(
        [&] {
          int st = 0;
          const pid_t r = ::waitpid(pid_, &st, WNOHANG);
          if (r == pid_) {
            status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
            pid_ = -1;
            return true;
          }
          return false;
        },
        timeout_s);
    return done;
  }
  bool running() {
    if (pid_ <= 0) return false;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
      pid_ = -1;
      return false;
    }
    return true;
  }
  std::string log() const { return read_text(log_); }
  // Waits for a log line containing `needle`; returns that line ("" on timeout).
  std::string wait_for_line(const std::string& needle, double timeout_s) const {
    std::string found;
    wait_until(
        [&] {
          std::istringstream in(log());
          std::string line;
          while (std::getline(in, line)) {
            if (line.find(needle) != std::string::npos && in.good()) {
              found = line;
              return true;
            }
          }
          return false;
        },
        timeout_s);
    return found;
  }
  int status() const { return status_; }
  pid_t pid() const { return pid_; }

 private:
  std::string log_, name_;
  pid_t pid_ = -1;
  int status_ = -1;
};

// Runs a command to completion (with a timeout); returns its exit status, output in *out.
inline int run_command(const std::vector<std::string>& argv, std::string* out,
                       double timeout_s = 60, const std::vector<std::string>& extra_env = {}) {
  const std::string dir = temp_dir("cmd");
  const std::string log = dir + "/out.txt";
  int status;
  {
    Process p(argv, log, extra_env);
    if (!p.wait_exit(timeout_s)) p.stop();
    status = p.status();
  }
  if (out) *out = read_text(log);
  ::unlink(log.c_str());
  ::rmdir(dir.c_str());
  return status;
}

// The words of the command in environment variable `env` (e.g. "qemu-arm -cpu arm926
// BIN" for the arm: runs), else `fallback` (the native build).
inline std::vector<std::string> command_words(const char* env, const std::string& fallback) {
  const char* value = std::getenv(env);
  std::istringstream in(value && *value ? value : fallback);
  std::vector<std::string> words;
  std::string w;
  while (in >> w)
    words.push_back(w);
  return words;
}

}  // namespace tandem::test
