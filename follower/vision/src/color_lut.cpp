#include "tandem/vision/color_lut.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/vision/yuv.hpp"

namespace tandem::vision {

namespace {
// Mean 8-bit value per bin of a 256-entry bin table; empty bins filled from neighbours.
std::array<double, 32> bin_means(const std::array<uint8_t, 256>& table) {
  std::array<double, 32> sum{}, n{};
  for (int v = 0; v < 256; ++v) {
    sum[table[size_t(v)]] += v;
    n[table[size_t(v)]] += 1;
  }
  std::array<double, 32> mean{};
  for (int b = 0; b < 32; ++b)
    mean[size_t(b)] = n[size_t(b)] > 0 ? sum[size_t(b)] / n[size_t(b)] : -1;
  for (int b = 0; b < 32; ++b) {
    if (mean[size_t(b)] >= 0) continue;
    for (int d = 1; d < 32; ++d) {
      if (b - d >= 0 && n[size_t(b - d)] > 0) {
        mean[size_t(b)] = mean[size_t(b - d)];
        break;
      }
      if (b + d < 32 && n[size_t(b + d)] > 0) {
        mean[size_t(b)] = mean[size_t(b + d)];
        break;
      }
    }
  }
  return mean;
}
}  // namespace

double ColorLut::bin_value(int bin5) {
  static const std::array<double, 32> m = bin_means(kBin);
  return m[size_t(bin5 & 31)];
}

double ColorLut::chroma_bin_value(int bin5) {
  static const std::array<double, 32> m = bin_means(kChromaBin);
  return m[size_t(bin5 & 31)];
}

ColorLut ColorLut::from_model(const ColorModel& model) {
  ColorLut lut;
  for (int r = 0; r < 32; ++r) {
    for (int g = 0; g < 32; ++g) {
      for (int b = 0; b < 32; ++b) {
        const int i = (r << 10) | (g << 5) | b;
        const double vr = bin_value(r), vg = bin_value(g), vb = bin_value(b);
        if (model.contains(vr, vg, vb)) {
          lut.set(i, true);
        } else if (model.grows(vr, vg, vb)) {
          lut.set_grow(i);
        }
      }
    }
  }
  return lut;
}

int ColorLut::count() const {
  return static_cast<int>(
      std::count_if(table_.begin(), table_.end(), [](uint8_t v) { return v == kMarker; }));
}

int ColorLut::grow_count() const {
  return static_cast<int>(
      std::count_if(table_.begin(), table_.end(), [](uint8_t v) { return v == kGrow; }));
}

ColorLut ColorLut::to_yuv() const {
  ColorLut out;
  auto q = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0))); };
  for (int y = 0; y < 32; ++y) {
    for (int u = 0; u < 32; ++u) {
      for (int v = 0; v < 32; ++v) {
        const Rgb c = yuv_to_rgb({bin_value(y), chroma_bin_value(u), chroma_bin_value(v)});
        out.table_[size_t((y << 10) | (u << 5) | v)] =
            table_[size_t(index(q(c.r), q(c.g), q(c.b)))];
      }
    }
  }
  return out;
}

}  // namespace tandem::vision
