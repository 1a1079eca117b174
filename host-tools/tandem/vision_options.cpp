#include "vision_options.hpp"

#include <vector>

namespace tandem::cli {

std::optional<vision::PixelFormat> parse_bayer_option(const std::string& text) {
  if (text.empty()) return std::nullopt;
  vision::PixelFormat f;
  if (!vision::parse_pixel_format(text, &f) || !vision::is_bayer(f)) {
    throw Failure("--bayer: unknown Bayer phase '" + text + "' (RGGB, GRBG, GBRG, BGGR)",
                  Exit::Usage);
  }
  return f;
}

vision::ColorLut load_color_lut(const std::string& path) {
  if (path.empty()) return vision::ColorLut::from_model(vision::ColorModel{});
  // A bad --lut is a usage error (exit 2), reported before any frame is read.
  std::vector<uint8_t> bytes;
  try {
    bytes = read_binary_file(path);
  } catch (const Failure& e) {
    throw Failure(e.what(), Exit::Usage);
  }
  try {
    return vision::decode_lut(bytes.data(), bytes.size(), path);
  } catch (const std::runtime_error& e) {
    throw Failure(e.what(), Exit::Usage);
  }
}

vision::SubpixelMethod parse_subpixel_option(const std::string& text) {
  if (text == "chords") return vision::SubpixelMethod::Chords;
  if (text == "centroid") return vision::SubpixelMethod::Centroid;
  throw Failure("--subpixel: expected chords or centroid, got '" + text + "'", Exit::Usage);
}

}  // namespace tandem::cli
