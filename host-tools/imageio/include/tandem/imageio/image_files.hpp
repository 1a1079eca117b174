// Reading and writing 8-bit images. Every failure throws ImageError whose message starts
// with the file name: "<path>: <reason>".
#pragma once

#include <stdint.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace tandem::imageio {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Image {
  int width = 0, height = 0;
  int channels = 1;                   // 1 (grey / raw mosaic) or 3 (RGB)
  std::vector<uint8_t> pixels;        // row-major, channels interleaved
  std::vector<std::string> comments;  // PGM comment lines, without the '#'
};

// Limits checked from the header before pixels are allocated: far above any camera
// frame (640x480) or rendered image, far below what a crafted header can claim.
constexpr int kMaxImageSide = 8192;
constexpr uint64_t kMaxImageBytes = 64ull << 20;

// PGM P5 with maxval 255 (binary, 8 bits per sample).
Image read_pgm(const std::string& path);
void write_pgm(const std::string& path, const uint8_t* data, int width, int height,
               const std::vector<std::string>& comments = {});

// PNG: grey or colour of any bit depth is read as 8-bit grey or RGB (alpha dropped).
Image read_png(const std::string& path);
void write_png(const std::string& path, const uint8_t* data, int width, int height, int channels);

// A headerless file that must hold exactly `expected_bytes`.
std::vector<uint8_t> read_raw(const std::string& path, size_t expected_bytes);
void write_raw(const std::string& path, const uint8_t* data, size_t bytes);

}  // namespace tandem::imageio
