#include <fstream>
#include <iterator>

#include "tandem/imageio/image_files.hpp"

namespace tandem::imageio {

std::vector<uint8_t> read_raw(const std::string& path, size_t expected_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageError(path + ": cannot open for reading");
  std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ImageError(path + ": read error");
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
