// A whole file in one sized read (a byte-by-byte stream copy cost 0.4 ms per 640x480
// frame); errors name the file. For frames, LUTs and any other whole binary file.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

namespace tandem::imageio {

// Throws ImageError "<path>: cannot open for reading" / "read error" / "larger than ...".
std::vector<uint8_t> read_file_bytes(const std::string& path);

}  // namespace tandem::imageio
