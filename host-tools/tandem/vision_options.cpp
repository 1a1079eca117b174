#include "vision_options.hpp"

#include <vector>

namespace tandem::cli {

std::optional<vision::PixelFormat> parse_bayer_option(const std::string& text) {
  if (text.empty()) return std::nullopt;
  vision::PixelFormat f;
  if (!vision::parse_pixel_format(text, &f) || !vision::is_bayer(f)) {
    throw Failure("--bayer: unknown Bayer phase '" + text + "' (RGGB, GRBG, GBRG, BGGR)");
  }
  return f;
}

vision::ColorLut load_color_lut(const std::string& path) {
  if (path.empty()) return vision::ColorLut::from_model(vision::ColorModel{});
  const std::vector<uint8_t> bytes = read_binary_file(path);
  try {
    return vision::decode_lut(bytes.data(), bytes.size(), path);
  } catch (const std::runtime_error& e) {
    throw Failure(e.what());
  }
}

vision::SubpixelMethod parse_subpixel_option(const std::string& text) {
  if (text == "chords") return vision::SubpixelMethod::chords;
  if (text == "centroid") return vision::SubpixelMethod::centroid;
  throw Failure("--subpixel: expected chords or centroid, got '" + text + "'");
}

}  // namespace tandem::cli
