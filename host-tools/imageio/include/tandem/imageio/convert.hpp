// Pixel-format conversions for viewing and for feeding colour images to the detector.
#pragma once

#include <stdint.h>

#include <vector>

#include "tandem/vision/pixel_format.hpp"

namespace tandem::imageio {

// Bilinear demosaic of an 8-bit Bayer mosaic to RGB (raw camera colours, no white balance).
std::vector<uint8_t> demosaic(const uint8_t* bayer, int width, int height,
                              vision::PixelFormat phase);
// YUYV 4:2:2 (BT.601 limited range) to RGB.
std::vector<uint8_t> yuyv_to_rgb(const uint8_t* yuyv, int width, int height);
// RGB to a Bayer mosaic of the given phase (keeps one channel per pixel).
std::vector<uint8_t> mosaic(const uint8_t* rgb, int width, int height, vision::PixelFormat phase);
// RGB to YUYV 4:2:2 (BT.601 limited range; U and V averaged over each pixel pair).
std::vector<uint8_t> rgb_to_yuyv(const uint8_t* rgb, int width, int height);

}  // namespace tandem::imageio
