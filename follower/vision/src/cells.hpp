// The detector's view of a frame as a lattice of 2x2-pixel cells, one adapter per pixel
// format: where a cell is, its colour-LUT key and its colour. Private to tandem_vision
// (detector.cpp); templates, so the scan and fill loops inline them.
#pragma once

#include <stdint.h>

#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/pixel_format.hpp"
#include "tandem/vision/white_balance.hpp"

namespace tandem::vision::detail {

// One Bayer quad per cell: key from the white-balanced (R, (G1+G2)/2, B); colour
// (2R, G1+G2, 2B) raw.
struct BayerCells {
  static constexpr int kCellBytes = 2;
  static constexpr bool kHasPre = true;
  const uint8_t* data;
  int stride;
  int o_r, o_g1, o_g2, o_b;  // byte offsets inside the quad
  const BalancedBins* bins;
  const uint8_t* cell(int qx, int qy) const { return data + 2 * qy * stride + 2 * qx; }
  int row_step() const { return 2 * stride; }
  int key(const uint8_t* c) const {
    return bins->r_index[c[o_r]] | ColorLut::kIndexGSum[c[o_g1] + c[o_g2]] | bins->b_bin[c[o_b]];
  }
  void colour(const uint8_t* c, int out[3]) const {
    out[0] = 2 * c[o_r];
    out[1] = c[o_g1] + c[o_g2];
    out[2] = 2 * c[o_b];
  }
  // Index into the (R, B) pre-test table: if that says no, no green makes the quad the
  // marker's colour (most backgrounds: the marker needs B well below R).
  int pre_key(const uint8_t* c) const { return bins->r_pre[c[o_r]] | bins->b_bin[c[o_b]]; }
};

// Two YUYV pixel pairs (a 2x2 block) per cell: key from the block means of (Y, U, V);
// colour (sum Y, 2 sum U, 2 sum V) on the same 0..1020 scale.
struct YuyvCells {
  static constexpr int kCellBytes = 4;
  static constexpr bool kHasPre = false;
  int pre_key(const uint8_t*) const { return 0; }
  const uint8_t* data;
  int stride;
  const uint8_t* cell(int qx, int qy) const { return data + 2 * qy * stride + 4 * qx; }
  int row_step() const { return 2 * stride; }
  int key(const uint8_t* c) const {
    const uint8_t* d = c + stride;
    const int y = (c[0] + c[2] + d[0] + d[2] + 2) >> 2;
    const int u = (c[1] + d[1] + 1) >> 1;
    const int v = (c[3] + d[3] + 1) >> 1;
    return ColorLut::yuv_index(y, u, v);
  }
  void colour(const uint8_t* c, int out[3]) const {
    const uint8_t* d = c + stride;
    out[0] = c[0] + c[2] + d[0] + d[2];
    out[1] = 2 * (c[1] + d[1]);
    out[2] = 2 * (c[3] + d[3]);
  }
};

inline BayerCells bayer_cells(const ImageView& f, const BalancedBins* bins) {
  BayerCells b{f.data, f.stride, 0, 0, 0, 0, bins};
  bool first_green = true;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const int off = dy * f.stride + dx;
      switch (bayer_channel(f.format, dx, dy)) {
        case 0:
          b.o_r = off;
          break;
        case 2:
          b.o_b = off;
          break;
        default:
          (first_green ? b.o_g1 : b.o_g2) = off;
          first_green = false;
      }
    }
  }
  return b;
}

}  // namespace tandem::vision::detail
