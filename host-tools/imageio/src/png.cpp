// PNG through libpng's simplified API (png_image), which handles every bit depth and
// colour type and reports errors as text.
#include <png.h>

#include <cstring>
#include <filesystem>
#include <system_error>

#include "tandem/imageio/image_files.hpp"

namespace tandem::imageio {

namespace {
// deflate expands at most ~1032:1; rows carry one filter byte. A file too small for
// the pixels its header claims is refused before anything is allocated for them.
constexpr double kMaxDeflateRatio = 1100;

void check_png_size(const std::string& path, const png_image& im) {
  const uint64_t w = im.width, h = im.height;
  const std::string dims = std::to_string(w) + "x" + std::to_string(h);
  if (w > uint64_t(kMaxImageSide) || h > uint64_t(kMaxImageSide))
    throw ImageError(path + ": PNG is " + dims + ", larger than " + std::to_string(kMaxImageSide) +
                     " pixels a side");
  const uint64_t decoded = uint64_t(PNG_IMAGE_SIZE(im));
  if (decoded > kMaxImageBytes)
    throw ImageError(path + ": PNG " + dims + " would need " + std::to_string(decoded >> 20) +
                     " MiB, more than " + std::to_string(kMaxImageBytes >> 20));
  std::error_code ec;
  const uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  const uint64_t raw = h * (uint64_t(PNG_IMAGE_ROW_STRIDE(im)) + 1);
  if (!ec && double(file_bytes) * kMaxDeflateRatio < double(raw))
    throw ImageError(path + ": truncated PNG (" + std::to_string(file_bytes) +
                     " bytes cannot hold " + dims + " pixels)");
}
}  // namespace

Image read_png(const std::string& path) {
  png_image im;
  std::memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path.c_str())) {
    throw ImageError(path + ": cannot read PNG (" + im.message + ")");
  }
  Image img;
  const bool colour = (im.format & PNG_FORMAT_FLAG_COLOR) != 0;
  im.format = colour ? PNG_FORMAT_RGB : PNG_FORMAT_GRAY;
  img.width = int(im.width);
  img.height = int(im.height);
  img.channels = colour ? 3 : 1;
  try {
    check_png_size(path, im);
  } catch (...) {
    png_image_free(&im);
    throw;
  }
  img.pixels.resize(PNG_IMAGE_SIZE(im));
  // A grey PNG holds raw values (a Bayer mosaic): no gamma conversion wanted.
  if (!png_image_finish_read(&im, nullptr, img.pixels.data(), 0, nullptr)) {
    const std::string msg = im.message;
    png_image_free(&im);
    throw ImageError(path + ": cannot decode PNG (" + msg + ")");
  }
  return img;
}

void write_png(const std::string& path, const uint8_t* data, int width, int height, int channels) {
  if (channels != 1 && channels != 3) throw ImageError(path + ": PNG needs 1 or 3 channels");
  png_image im;
  std::memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  im.width = png_uint_32(width);
  im.height = png_uint_32(height);
  im.format = channels == 3 ? PNG_FORMAT_RGB : PNG_FORMAT_GRAY;
  if (!png_image_write_to_file(&im, path.c_str(), 0, data, 0, nullptr)) {
    throw ImageError(path + ": cannot write PNG (" + im.message + ")");
  }
}

}  // namespace tandem::imageio
