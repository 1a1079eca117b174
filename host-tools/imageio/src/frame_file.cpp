#include "tandem/imageio/frame_file.hpp"

#include <algorithm>
#include <fstream>

#include "tandem/imageio/convert.hpp"

namespace tandem::imageio {

using vision::PixelFormat;

namespace {
std::string lower_extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

std::string magic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageError(path + ": cannot open for reading");
  char m[4] = {0, 0, 0, 0};
  in.read(m, 4);
  return std::string(m, size_t(in.gcount()));
}

void check_size(const std::string& path, int w, int h, const FrameOptions& o) {
  if (w != o.width || h != o.height) {
    throw ImageError(path + ": frame is " + std::to_string(w) + "x" + std::to_string(h) +
                     ", expected " + std::to_string(o.width) + "x" + std::to_string(o.height));
  }
}

PixelFormat phase_of(const Image& img, const FrameOptions& o) {
  if (o.bayer) return *o.bayer;
  for (const auto& c : img.comments) {
    const size_t at = c.find("bayer=");
    PixelFormat f;
    if (at != std::string::npos && vision::parse_pixel_format(c.substr(at + 6, 4), &f) &&
        vision::is_bayer(f)) {
      return f;
    }
  }
  return PixelFormat::BayerRggb;
}
}  // namespace

bool is_frame_file(const std::string& path) {
  const std::string e = lower_extension(path);
  return e == "pgm" || e == "png" || e == "yuyv" || e == "yuv";
}

Frame load_frame(const std::string& path, const FrameOptions& o) {
  Frame f;
  f.path = path;
  const std::string ext = lower_extension(path);
  const std::string m = magic(path);
  if (o.bayer && !vision::is_bayer(*o.bayer)) {
    throw ImageError(path + ": --bayer must name a Bayer phase");
  }
  if (m.size() >= 2 && m[0] == 'P' && m[1] == '5') {
    Image img = read_pgm(path);
    check_size(path, img.width, img.height, o);
    f.format = phase_of(img, o);
    f.width = img.width;
    f.height = img.height;
    f.bytes = std::move(img.pixels);
  } else if (m.size() == 4 && uint8_t(m[0]) == 0x89 && m.substr(1, 3) == "PNG") {
    Image img = read_png(path);
    check_size(path, img.width, img.height, o);
    f.format = phase_of(img, o);
    f.width = img.width;
    f.height = img.height;
    f.bytes = img.channels == 3 ? mosaic(img.pixels.data(), img.width, img.height, f.format)
                                : std::move(img.pixels);
  } else if (ext == "yuyv" || ext == "yuv") {
    f.format = PixelFormat::Yuyv;
    f.width = o.width;
    f.height = o.height;
    f.bytes = read_raw(path, size_t(o.width) * size_t(o.height) * 2);
  } else if (ext == "pgm" || ext == "png") {
    throw ImageError(path + ": not a " + ext + " file (bad signature)");
  } else {
    throw ImageError(path + ": unknown frame format (expected .pgm, .png, .yuyv or .yuv)");
  }
  if ((f.width & 1) || (f.height & 1)) throw ImageError(path + ": width and height must be even");
  return f;
}

std::vector<uint8_t> frame_rgb(const Frame& f) {
  if (f.format == PixelFormat::Yuyv) return yuyv_to_rgb(f.bytes.data(), f.width, f.height);
  return demosaic(f.bytes.data(), f.width, f.height, f.format);
}

}  // namespace tandem::imageio
