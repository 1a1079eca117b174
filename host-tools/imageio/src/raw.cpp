#include <fstream>

#include "tandem/imageio/file_bytes.hpp"

#include "tandem/imageio/image_files.hpp"

namespace tandem::imageio {

std::vector<uint8_t> read_raw(const std::string& path, size_t expected_bytes) {
  const std::vector<uint8_t> b = read_file_bytes(path);
  if (b.size() != expected_bytes) {
    throw ImageError(path + ": " + std::to_string(b.size()) + " bytes, expected " +
                     std::to_string(expected_bytes));
  }
  return b;
}

void write_raw(const std::string& path, const uint8_t* data, size_t bytes) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw ImageError(path + ": cannot open for writing");
  out.write(reinterpret_cast<const char*>(data), std::streamsize(bytes));
  if (!out) throw ImageError(path + ": write error");
}

}  // namespace tandem::imageio
