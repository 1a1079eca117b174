// Colour lookup table: one byte per colour bin, 5 bits per channel (32 768 bins), 1 where
// the colour is the marker's. Indexed by camera RGB for Bayer frames; the detector derives
// a (Y, U, V)-indexed table from it for YUYV frames.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <array>
#include <string>
#include <vector>

#include "tandem/vision/color_model.hpp"

namespace tandem::vision {

// Bins are square-root companded: bin(v) = floor(2 sqrt(v)) for 8-bit v, 1-2 DN wide in
// the dark and 16 DN near white, so a shaded ball keeps a well-defined hue. YUYV tables
// use the same bins for Y and signed square-root bins for U and V around 128.
class ColorLut {
 public:
  static constexpr int kBits = 5;
  static constexpr int kSize = 1 << (3 * kBits);

  // 8-bit value -> 5-bit bin, and the bin of the mean of two values from their sum.
  static constexpr std::array<uint8_t, 256> kBin = [] {
    std::array<uint8_t, 256> t{};
    for (int v = 0; v < 256; ++v) {
      int q = 0;
      while ((q + 1) * (q + 1) <= 4 * v)
        ++q;
      t[size_t(v)] = uint8_t(q);
    }
    return t;
  }();
  static constexpr std::array<uint8_t, 511> kBinSum = [] {
    std::array<uint8_t, 511> t{};
    for (int s = 0; s < 511; ++s) {
      int q = 0;
      while ((q + 1) * (q + 1) <= 2 * s)  // floor(2 sqrt(s / 2))
        ++q;
      t[size_t(s)] = uint8_t(q);
    }
    return t;
  }();
  // Chroma (U or V, 8-bit around 128) -> bin: 16 + floor(sqrt(2 c)) above 128,
  // 15 - floor(sqrt(2 (|c| - 1))) below.
  static constexpr std::array<uint8_t, 256> kChromaBin = [] {
    std::array<uint8_t, 256> t{};
    for (int v = 0; v < 256; ++v) {
      const int c = v - 128;
      const int m = c >= 0 ? 2 * c : 2 * (-c - 1);
      int q = 0;
      while ((q + 1) * (q + 1) <= m)
        ++q;
      if (q > 15) q = 15;
      t[size_t(v)] = uint8_t(c >= 0 ? 16 + q : 15 - q);
    }
    return t;
  }();

  // The same bins pre-shifted into their place in an index (R << 10, G << 5), so that a
  // Bayer quad's index is three look-ups and two ORs.
  static constexpr std::array<uint16_t, 256> kIndexR = [] {
    std::array<uint16_t, 256> t{};
    for (size_t v = 0; v < 256; ++v)
      t[v] = uint16_t(kBin[v] << 10);
    return t;
  }();
  static constexpr std::array<uint16_t, 511> kIndexGSum = [] {
    std::array<uint16_t, 511> t{};
    for (size_t v = 0; v < 511; ++v)
      t[v] = uint16_t(kBinSum[v] << 5);
    return t;
  }();

  // Bin of an 8-bit camera RGB triple (R in the top bits).
  static constexpr int index(int r, int g, int b) {
    return (kBin[size_t(r)] << 10) | (kBin[size_t(g)] << 5) | kBin[size_t(b)];
  }
  // Bin of an 8-bit YUV triple (Y in the top bits).
  static constexpr int yuv_index(int y, int u, int v) {
    return (kBin[size_t(y)] << 10) | (kChromaBin[size_t(u)] << 5) | kChromaBin[size_t(v)];
  }
  // Representative 8-bit value of a bin: the mean of the values that fall in it (empty
  // bins take the nearest non-empty one's).
  static double bin_value(int bin5);
  static double chroma_bin_value(int bin5);

  // Entries: 0 not the marker; kMarker the marker's colour (a probe there seeds a region);
  // kGrow only near it (a region grows through it, it seeds none: hysteresis, so noise
  // on a dark or shaded side does not break a ball into fragments).
  static constexpr uint8_t kMarker = 1, kGrow = 2;

  ColorLut() { table_.fill(0); }
  // Every bin whose representative colour is inside the model (kMarker), or only inside
  // its looser grow box (kGrow).
  static ColorLut from_model(const ColorModel& model);

  bool contains(int r, int g, int b) const { return table_[size_t(index(r, g, b))] == kMarker; }
  uint8_t operator[](int bin) const { return table_[static_cast<size_t>(bin)]; }
  void set(int bin, bool marker) { table_[static_cast<size_t>(bin)] = marker ? kMarker : 0; }
  void set_grow(int bin) { table_[static_cast<size_t>(bin)] = kGrow; }
  const uint8_t* data() const { return table_.data(); }
  int count() const;       // bins marked kMarker
  int grow_count() const;  // bins marked kGrow

  // The same classification for YUYV frames, indexed by yuv_index(): each bin's
  // representative colour converted to RGB (BT.601 limited range) and looked up here.
  ColorLut to_yuv() const;

  bool operator==(const ColorLut& o) const { return table_ == o.table_; }

 private:
  std::array<uint8_t, kSize> table_;
};

// lut.bin (docs/vision.md): 32-byte header then the 32 768 entries (0 or 1: kGrow bins
// are not stored; a calibrated LUT has none).
//   0  8  magic "TANDMLUT"          12 4  entry count, uint32 LE (32768)
//   8  2  version, uint16 LE (1)    16 2  CRC-16/CCITT-FALSE of the entries, uint16 LE
//  10  1  bits per channel (5)      18 14 reserved, zero
//  11  1  index space (2 = camera RGB after the detector's per-frame white balance,
//         square-root companded bins, R in the top bits; 1, raw camera RGB, is refused)
constexpr size_t kLutFileSize = 32 + ColorLut::kSize;
std::vector<uint8_t> encode_lut(const ColorLut& lut);
// Throws std::runtime_error "<source>: <reason>" on anything but a valid lut.bin.
ColorLut decode_lut(const uint8_t* bytes, size_t size, const std::string& source);

}  // namespace tandem::vision
