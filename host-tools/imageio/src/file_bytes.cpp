#include "tandem/imageio/file_bytes.hpp"

#include <fstream>

#include "tandem/imageio/image_files.hpp"

namespace tandem::imageio {

std::vector<uint8_t> read_file_bytes(const std::string& path) {
  // Far above any frame (a 4K RGB PNG is < 30 MB); also stops a directory's bogus size.
  constexpr std::streamoff kMaxBytes = 256ll << 20;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ImageError(path + ": cannot open for reading");
  const std::streamoff size = in.tellg();
  if (size < 0) throw ImageError(path + ": read error");
  if (size > kMaxBytes) throw ImageError(path + ": larger than 256 MiB, not an image");
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
    throw ImageError(path + ": read error");
  return bytes;
}

}  // namespace tandem::imageio
