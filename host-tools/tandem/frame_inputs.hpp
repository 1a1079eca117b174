// Shared by the vision verbs: FRAME_OR_DIR arguments expanded to frame files (directories
// in name order, not recursive), and small file helpers with errors that name the file.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

namespace tandem::cli {

struct FrameInput {
  std::string path;
  std::string error;  // non-empty: this input cannot be used (reported, not fatal)
};

std::vector<FrameInput> expand_frame_inputs(const std::vector<std::string>& args);
// Whole file; throws Failure("<path>: ...").
std::string read_text_file(const std::string& path);
std::vector<uint8_t> read_binary_file(const std::string& path);
// "640x480" -> width, height; throws Failure naming the option.
void parse_size(const std::string& text, const std::string& option, int* width, int* height);

}  // namespace tandem::cli
