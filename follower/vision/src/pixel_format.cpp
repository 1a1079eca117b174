#include "tandem/vision/pixel_format.hpp"

namespace tandem::vision {

const char* to_string(PixelFormat f) {
  switch (f) {
    case PixelFormat::BayerRggb:
      return "RGGB";
    case PixelFormat::BayerGrbg:
      return "GRBG";
    case PixelFormat::BayerGbrg:
      return "GBRG";
    case PixelFormat::BayerBggr:
      return "BGGR";
    case PixelFormat::Yuyv:
      return "YUYV";
  }
  return "?";
}

bool parse_pixel_format(std::string_view name, PixelFormat* out) {
  if (name.size() != 4) return false;
  char up[4];
  for (int i = 0; i < 4; ++i) {
    const char c = name[static_cast<size_t>(i)];
    up[i] = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
  }
  const std::string_view u(up, 4);
  for (auto f : {PixelFormat::BayerRggb, PixelFormat::BayerGrbg, PixelFormat::BayerGbrg,
                 PixelFormat::BayerBggr, PixelFormat::Yuyv}) {
    if (u == to_string(f)) {
      *out = f;
      return true;
    }
  }
  return false;
}

}  // namespace tandem::vision
