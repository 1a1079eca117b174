// The follower's own readers for recorded frames (it cannot use host-tools/imageio):
//   .pgm          P5, maxval 255: a raw Bayer mosaic; phase from "# tandem bayer=XXXX"
//                 (written by `tandem render`), else RGGB;
//   .png          8-bit grey: a raw Bayer mosaic (phase RGGB); colour: re-mosaicked to RGGB;
//   .yuyv / .yuv  headerless packed YUYV of the expected size.
// Errors throw CameraError naming the file and what is wrong with it.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

#include "tandem/follower/runtime/frame_source.hpp"

namespace tandem::follower::runtime {

struct FrameFile {
  vision::PixelFormat format = vision::PixelFormat::BayerRggb;
  int width = 0, height = 0;
  std::vector<uint8_t> bytes;  // width * height * bytes_per_pixel(format), no padding
};

bool is_frame_file_name(const std::string& path);
// Reads `path` into *frame, reusing its storage; the size must be width x height.
void read_frame_file(const std::string& path, int width, int height, FrameFile* frame);

}  // namespace tandem::follower::runtime
