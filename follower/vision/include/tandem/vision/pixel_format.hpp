// Frame formats the detector reads, and a non-owning view of one frame.
// Pixel coordinates follow the camera model: (0, 0) is the centre of the top-left pixel.
#pragma once

#include <stdint.h>

#include <string_view>

namespace tandem::vision {

// Raw Bayer mosaics, named by the colours of the top-left 2x2 quad read row by row, and
// packed YUYV 4:2:2 (Y0 U Y1 V per pixel pair) as ordinary V4L2 webcams deliver.
enum class PixelFormat : uint8_t { BayerRggb, BayerGrbg, BayerGbrg, BayerBggr, Yuyv };

constexpr bool is_bayer(PixelFormat f) {
  return f != PixelFormat::Yuyv;
}

// Colour channel (0 red, 1 green, 2 blue) of raw pixel (x, y) of a Bayer mosaic.
constexpr int bayer_channel(PixelFormat f, int x, int y) {
  constexpr uint8_t kChannel[4][4] = {{0, 1, 1, 2}, {1, 0, 2, 1}, {1, 2, 0, 1}, {2, 1, 1, 0}};
  return kChannel[static_cast<int>(f) & 3][((y & 1) << 1) | (x & 1)];
}

// "RGGB", "GRBG", "GBRG", "BGGR", "YUYV".
const char* to_string(PixelFormat f);
// Case-insensitive inverse of to_string; false on an unknown name.
bool parse_pixel_format(std::string_view name, PixelFormat* out);

// Bytes per pixel row entry: 1 for Bayer, 2 for YUYV.
constexpr int bytes_per_pixel(PixelFormat f) {
  return is_bayer(f) ? 1 : 2;
}

struct ImageView {
  const uint8_t* data = nullptr;
  int width = 0;   // px, even
  int height = 0;  // px, even
  int stride = 0;  // bytes from one row to the next
  PixelFormat format = PixelFormat::BayerRggb;
};

}  // namespace tandem::vision
