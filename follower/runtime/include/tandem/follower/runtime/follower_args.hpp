// Command line of the follower program (main.cpp) and its operator input on stdin.
#pragma once

#include <stdint.h>

#include <optional>
#include <string>

namespace tandem::follower::runtime {

struct FollowerArgs {
  std::string camera, serial, config, log;
  std::string camera_info, pattern, mount;  // optional YAML files
  uint32_t baud = 115200;
  bool start = false;               // take off at once, as `start` on stdin
  bool exit_after_landing = false;  // finish once landed, not only after `quit`
  bool verbose = false;
  bool help = false;
};

extern const char* const kFollowerUsage;

// Empty on success, else a one-line usage error ("--camera URI is required").
std::string parse_follower_args(int argc, const char* const* argv, FollowerArgs* out);

enum class OperatorLine : uint8_t { Start, Land, Quit, Empty, Unknown };
// "start", "land", "quit" (also "s", "l", "q", "takeoff", "exit"), case-insensitive,
// surrounding blanks ignored.
OperatorLine parse_operator_line(const std::string& line);

}  // namespace tandem::follower::runtime
