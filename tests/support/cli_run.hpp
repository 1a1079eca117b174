// Test support: runs the `tandem` binary through the shell, stdout captured, stderr to a
// file in a directory the caller owns (ctest runs test cases as concurrent processes, so
// each process must use a directory of its own: see TempDir in process.hpp).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "process.hpp"

namespace tandem::test {

struct CliRun {
  int status = -1;  // exit status, -1 if killed by a signal
  std::string out, err;
};

// `bin args 2>dir/stderr.txt`; `args` is shell syntax.
inline CliRun run_cli(const std::string& bin, const std::string& args, const std::string& dir) {
  const std::string err_file = dir + "/stderr.txt";
  const std::string cmd = bin + " " + args + " 2>" + err_file;
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("popen failed: " + cmd);
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0)
    r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_file);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  return r;
}

// One JSON document per non-empty line.
inline std::vector<nlohmann::json> json_lines(const std::string& out) {
  std::vector<nlohmann::json> v;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) v.push_back(nlohmann::json::parse(line));
  return v;
}

// The `tandem` binary run from a test process's own temporary directory (ctest runs the
// test cases as concurrent processes, so none may share a stderr capture or a frame
// directory); removed when the sandbox goes away.
class CliSandbox {
 public:
  CliSandbox(std::string bin, const std::string& tag) : bin_(std::move(bin)), dir_(tag) {}
  CliRun run(const std::string& args) const { return run_cli(bin_, args, dir_.path); }
  // An empty directory `name` inside the sandbox.
  std::filesystem::path fresh_dir(const std::string& name) const {
    const std::filesystem::path d = std::filesystem::path(dir_.path) / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
  }

 private:
  std::string bin_;
  TempDir dir_;
};

}  // namespace tandem::test
