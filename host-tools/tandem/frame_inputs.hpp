// Shared by the vision verbs: FRAME_OR_DIR arguments expanded to frame files (directories
// in name order, not recursive), the loop that streams them through one process, and
// small file helpers with errors that name the file.
#pragma once

#include <stdint.h>

#include <functional>
#include <string>
#include <vector>

#include "tandem/imageio/frame_file.hpp"
#include "verbs.hpp"

namespace tandem::cli {

struct FrameInput {
  std::string path;
  std::string error;  // non-empty: this input cannot be used (reported, not fatal)
};

std::vector<FrameInput> expand_frame_inputs(const std::vector<std::string>& args);

struct FrameLoopCounts {
  int frames = 0;  // loaded and handed to on_frame
  int failed = 0;  // could not be used
};

// Loads the inputs one at a time, in order. One that cannot be used (missing, unreadable,
// wrong size, ...) is reported on stderr as "tandem <verb>: <file>: <why>" (with `json`
// also as a {"file", "error"} line on stdout), passed to `on_error` if given, and skipped;
// the others go to `on_frame` with the time spent loading them (ms).
FrameLoopCounts for_each_frame(
    const std::vector<std::string>& args, const imageio::FrameOptions& options,
    const std::string& verb, bool json,
    const std::function<void(const std::string& path, const imageio::Frame& frame, double load_ms)>&
        on_frame,
    const std::function<void(const std::string& path, const std::string& error)>& on_error = {});

// If some inputs failed: "tandem <verb>: N of M inputs could not be processed" on stderr
// and exit status 1.
void report_failed_inputs(const FrameLoopCounts& counts, const std::string& verb, Context& ctx);
// Whole file; throws Failure("<path>: ...").
std::string read_text_file(const std::string& path);
std::vector<uint8_t> read_binary_file(const std::string& path);
// "640x480" -> width, height; throws Failure naming the option.
void parse_size(const std::string& text, const std::string& option, int* width, int* height);

}  // namespace tandem::cli
