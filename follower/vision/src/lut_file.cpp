// lut.bin encoding (layout in color_lut.hpp and docs/vision.md).
#include <cstring>
#include <stdexcept>

#include "tandem/crc16.hpp"
#include "tandem/vision/color_lut.hpp"

namespace tandem::vision {

namespace {
constexpr char kMagic[8] = {'T', 'A', 'N', 'D', 'M', 'L', 'U', 'T'};
constexpr uint16_t kVersion = 1;

void put16(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
uint32_t get16(const uint8_t* p) {
  return p[0] | (uint32_t(p[1]) << 8);
}
uint32_t get32(const uint8_t* p) {
  return get16(p) | (get16(p + 2) << 16);
}
}  // namespace

std::vector<uint8_t> encode_lut(const ColorLut& lut) {
  std::vector<uint8_t> out(kLutFileSize, 0);
  std::memcpy(out.data(), kMagic, 8);
  put16(&out[8], kVersion);
  out[10] = ColorLut::kBits;
  out[11] = 2;  // camera RGB after the per-frame white balance, square-root companded bins
  put16(&out[12], ColorLut::kSize & 0xFFFF);
  put16(&out[14], ColorLut::kSize >> 16);
  for (int i = 0; i < ColorLut::kSize; ++i)  // kGrow bins are not stored (format v1: 0 / 1)
    out[size_t(32 + i)] = lut[i] == ColorLut::kMarker ? 1 : 0;
  put16(&out[16], crc16(&out[32], ColorLut::kSize));
  return out;
}

ColorLut decode_lut(const uint8_t* bytes, size_t size, const std::string& source) {
  auto fail = [&](const std::string& why) { throw std::runtime_error(source + ": " + why); };
  if (size < 32 || std::memcmp(bytes, kMagic, 8) != 0) fail("not a lut.bin file (bad magic)");
  if (get16(bytes + 8) != kVersion) {
    fail("unsupported lut.bin version " + std::to_string(get16(bytes + 8)));
  }
  if (bytes[11] == 1) {
    fail(
        "index space 1 (raw camera RGB, before the detector's per-frame white balance): "
        "run tandem calibrate-color again");
  }
  if (bytes[10] != ColorLut::kBits || bytes[11] != 2) {
    fail("unsupported table layout (bits " + std::to_string(bytes[10]) + ", index space " +
         std::to_string(bytes[11]) + ")");
  }
  if (get32(bytes + 12) != ColorLut::kSize) fail("entry count is not 32768");
  if (size != kLutFileSize) {
    fail("size " + std::to_string(size) + " bytes, expected " + std::to_string(kLutFileSize));
  }
  for (int i = 18; i < 32; ++i) {
    if (bytes[i] != 0) fail("reserved header bytes are not zero");
  }
  if (crc16(bytes + 32, ColorLut::kSize) != get16(bytes + 16)) fail("CRC mismatch (corrupt table)");
  ColorLut lut;
  for (int i = 0; i < ColorLut::kSize; ++i) {
    const uint8_t v = bytes[32 + i];
    if (v > 1)
      fail("entry " + std::to_string(i) + " holds " + std::to_string(v) + " (0 or 1 expected)");
    lut.set(i, v != 0);
  }
  return lut;
}

}  // namespace tandem::vision
