// For fuzz targets whose parser takes a path: the input written to one file per
// process (libFuzzer runs one input at a time per process).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace tandem::fuzz {

inline std::string input_file(const uint8_t* data, size_t size, const char* extension) {
  const std::string path =
      "/tmp/tandem-fuzz-" + std::to_string(::getpid()) + std::string(".") + extension;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return path;
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace tandem::fuzz
