// One loader for every frame file the tools accept, giving a detector-ready frame:
//   .pgm  P5 raw Bayer mosaic; phase from --bayer, else from a "# tandem bayer=XXXX"
//         comment (written by `tandem render`), else RGGB;
//   .png  grey: a raw Bayer mosaic as above; colour: re-mosaicked to the Bayer phase;
//   .yuyv / .yuv  headerless packed YUYV of the expected size.
// Sizes must match the expected width x height. Errors throw ImageError naming the file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tandem/imageio/image_files.hpp"
#include "tandem/vision/pixel_format.hpp"

namespace tandem::imageio {

struct FrameOptions {
  std::optional<vision::PixelFormat> bayer;  // overrides the file's own phase
  int width = 640, height = 480;             // expected size, px
};

struct Frame {
  std::string path;
  vision::PixelFormat format = vision::PixelFormat::BayerRggb;
  int width = 0, height = 0;
  std::vector<uint8_t> bytes;
  vision::ImageView view() const {
    return {bytes.data(), width, height, width * vision::bytes_per_pixel(format), format};
  }
};

Frame load_frame(const std::string& path, const FrameOptions& options);
// The frame as RGB for viewing or colour sampling (demosaic or YUYV conversion).
std::vector<uint8_t> frame_rgb(const Frame& frame);
// Is `path` a file name load_frame() understands (by extension)?
bool is_frame_file(const std::string& path);

}  // namespace tandem::imageio
