#include <cctype>
#include <fstream>

#include "tandem/imageio/file_bytes.hpp"

#include "tandem/imageio/image_files.hpp"

namespace tandem::imageio {

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw ImageError(path + ": " + why);
}

}  // namespace

Image read_pgm(const std::string& path) {
  const std::vector<uint8_t> b = read_file_bytes(path);
  if (b.size() < 2 || b[0] != 'P' || b[1] != '5') fail(path, "not a binary PGM (P5) file");
  Image img;
  size_t i = 2;
  // Header tokens, separated by whitespace, with '#' comments to the end of a line.
  auto token = [&](const char* what) -> long {
    for (;;) {
      while (i < b.size() && std::isspace(b[i]))
        ++i;
      if (i < b.size() && b[i] == '#') {
        const size_t start = ++i;
        while (i < b.size() && b[i] != '\n')
          ++i;
        std::string c(b.begin() + long(start), b.begin() + long(i));
        while (!c.empty() && c.front() == ' ')
          c.erase(c.begin());
        img.comments.push_back(c);
        continue;
      }
      break;
    }
    if (i >= b.size() || !std::isdigit(b[i]))
      fail(path, std::string("bad PGM header (") + what + ")");
    long v = 0;
    while (i < b.size() && std::isdigit(b[i])) {
      v = v * 10 + (b[i] - '0');
      if (v > 1 << 20) fail(path, std::string("bad PGM header (") + what + " too large)");
      ++i;
    }
    return v;
  };
  const long w = token("width"), h = token("height"), maxval = token("maxval");
  if (w <= 0 || h <= 0) fail(path, "bad PGM header (zero size)");
  if (w > kMaxImageSide || h > kMaxImageSide)
    fail(path, "PGM is " + std::to_string(w) + "x" + std::to_string(h) + ", larger than " +
                   std::to_string(kMaxImageSide) + " pixels a side");
  if (maxval != 255) {
    fail(path, "PGM maxval " + std::to_string(maxval) + " unsupported (8-bit, maxval 255 only)");
  }
  if (i >= b.size() || !std::isspace(b[i])) fail(path, "bad PGM header (no separator before data)");
  ++i;
  const size_t need = size_t(w) * size_t(h);
  if (b.size() - i < need) {
    fail(path, "truncated PGM: " + std::to_string(b.size() - i) + " data bytes, " +
                   std::to_string(need) + " needed for " + std::to_string(w) + "x" +
                   std::to_string(h));
  }
  img.width = int(w);
  img.height = int(h);
  img.channels = 1;
  img.pixels.assign(b.begin() + long(i), b.begin() + long(i + need));
  return img;
}

void write_pgm(const std::string& path, const uint8_t* data, int width, int height,
               const std::vector<std::string>& comments) {
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot open for writing");
  out << "P5\n";
  for (const auto& c : comments)
    out << "# " << c << "\n";
  out << width << " " << height << "\n255\n";
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size_t(width) * size_t(height)));
  if (!out) fail(path, "write error");
}

}  // namespace tandem::imageio
