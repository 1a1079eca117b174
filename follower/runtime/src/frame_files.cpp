#include "tandem/follower/runtime/frame_files.hpp"

#ifdef TANDEM_FOLLOWER_HAVE_PNG
#include <png.h>
#endif

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tandem::follower::runtime {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw CameraError("replay frame " + path + ": " + why);
}

std::string lower_extension(const std::string& path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  for (char& c : e)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// The whole file in one sized read (a frame is read per replayed frame).
void read_whole(const std::string& path, std::vector<uint8_t>* out) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) fail(path, std::string("cannot open (") + std::strerror(errno) + ")");
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  std::fseek(f, 0, SEEK_SET);
  if (size < 0 || size > (64 << 20)) {
    std::fclose(f);
    fail(path, "not a regular file of at most 64 MiB");
  }
  out->resize(size_t(size));
  const size_t got = size ? std::fread(out->data(), 1, size_t(size), f) : 0;
  std::fclose(f);
  if (got != size_t(size)) fail(path, "read error");
}

void check_size(const std::string& path, int w, int h, int width, int height) {
  if (w != width || h != height) {
    fail(path, std::to_string(w) + "x" + std::to_string(h) + ", expected " + std::to_string(width) +
                   "x" + std::to_string(height));
  }
}

void read_pgm(const std::string& path, int width, int height, FrameFile* frame,
              std::vector<uint8_t>* buf) {
  read_whole(path, buf);
  const std::vector<uint8_t>& b = *buf;
  if (b.size() < 2 || b[0] != 'P' || b[1] != '5') fail(path, "not a binary PGM (P5) file");
  size_t i = 2;
  frame->format = vision::PixelFormat::BayerRggb;
  auto token = [&](const char* what) -> long {
    for (;;) {
      while (i < b.size() && std::isspace(b[i]))
        ++i;
      if (i >= b.size() || b[i] != '#') break;
      const size_t start = i + 1;
      while (i < b.size() && b[i] != '\n')
        ++i;
      const std::string c(b.begin() + long(start), b.begin() + long(i));
      const size_t at = c.find("tandem bayer=");
      if (at != std::string::npos) {
        vision::PixelFormat f;
        if (vision::parse_pixel_format(c.substr(at + 13, 4), &f)) frame->format = f;
      }
    }
    long v = 0;
    if (i >= b.size() || !std::isdigit(b[i]))
      fail(path, std::string("bad PGM header (") + what + ")");
    while (i < b.size() && std::isdigit(b[i]) && v < (1 << 20))
      v = v * 10 + (b[i++] - '0');
    return v;
  };
  const long w = token("width"), h = token("height"), maxval = token("maxval");
  if (maxval != 255) fail(path, "PGM maxval " + std::to_string(maxval) + " (8-bit only)");
  check_size(path, int(w), int(h), width, height);
  ++i;  // the single whitespace before the data
  const size_t need = size_t(w) * size_t(h);
  if (i > b.size() || b.size() - i < need) fail(path, "truncated PGM data");
  frame->bytes.assign(b.begin() + long(i), b.begin() + long(i + need));
}

#ifdef TANDEM_FOLLOWER_HAVE_PNG
void read_png(const std::string& path, int width, int height, FrameFile* frame) {
  png_image im;
  std::memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path.c_str()))
    fail(path, std::string("cannot read PNG (") + im.message + ")");
  const bool colour = (im.format & PNG_FORMAT_FLAG_COLOR) != 0;
  if (int(im.width) != width || int(im.height) != height) {
    png_image_free(&im);
    check_size(path, int(im.width), int(im.height), width, height);
  }
  im.format = colour ? PNG_FORMAT_RGB : PNG_FORMAT_GRAY;
  std::vector<uint8_t> px(PNG_IMAGE_SIZE(im));
  if (!png_image_finish_read(&im, nullptr, px.data(), 0, nullptr))
    fail(path, std::string("cannot decode PNG (") + im.message + ")");
  frame->format = vision::PixelFormat::BayerRggb;
  if (!colour) {
    frame->bytes.swap(px);
    return;
  }
  // Keep the one channel an RGGB sensor would have measured at each pixel.
  frame->bytes.resize(size_t(width) * size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int c = vision::bayer_channel(frame->format, x, y);
      frame->bytes[size_t(y) * size_t(width) + size_t(x)] =
          px[(size_t(y) * size_t(width) + size_t(x)) * 3 + size_t(c)];
    }
}
#endif

}  // namespace

bool is_frame_file_name(const std::string& path) {
  const std::string e = lower_extension(path);
  return e == "pgm" || e == "png" || e == "yuyv" || e == "yuv";
}

void read_frame_file(const std::string& path, int width, int height, FrameFile* frame) {
  static thread_local std::vector<uint8_t> buf;
  const std::string e = lower_extension(path);
  frame->width = width;
  frame->height = height;
  if (e == "pgm") {
    read_pgm(path, width, height, frame, &buf);
  } else if (e == "png") {
#ifdef TANDEM_FOLLOWER_HAVE_PNG
    read_png(path, width, height, frame);
#else
    fail(path, "PNG support is not built into this follower (no libpng); convert to PGM");
#endif
  } else if (e == "yuyv" || e == "yuv") {
    read_whole(path, &frame->bytes);
    const size_t need = size_t(width) * size_t(height) * 2;
    if (frame->bytes.size() != need) {
      fail(path, std::to_string(frame->bytes.size()) + " bytes, a " + std::to_string(width) + "x" +
                     std::to_string(height) + " YUYV frame has " + std::to_string(need));
    }
    frame->format = vision::PixelFormat::Yuyv;
  } else {
    fail(path, "unknown frame file type (use .pgm, .png or .yuyv)");
  }
}

}  // namespace tandem::follower::runtime
