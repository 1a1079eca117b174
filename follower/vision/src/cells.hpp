// The detector's view of a frame as a lattice of 2x2-pixel cells, one adapter per pixel
// format: where a cell is, its colour-LUT key and its colour. Private to tandem_vision
// (detector.cpp); templates, so the scan and fill loops inline them.
#pragma once

#include <stdint.h>

#include <cstring>

#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/detector.hpp"
#include "tandem/vision/pixel_format.hpp"
#include "tandem/vision/white_balance.hpp"

namespace tandem::vision::detail {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "BayerCells::any_candidate16: 16-bit lanes");

// One Bayer quad per cell: key from the white-balanced (R, (G1+G2)/2, B); colour
// (2R, G1+G2, 2B) raw.
struct BayerCells {
  static constexpr int kCellBytes = 2;
  static constexpr bool kHasPre = true;
  const uint8_t* data;
  int stride;
  int o_r, o_g1, o_g2, o_b;  // byte offsets inside the quad
  const BalancedBins* bins;
  int r_row = 0, b_row = 0;      // byte offset of R's / B's pixel row in a quad (0 or stride)
  int r_shift = 0, b_shift = 0;  // 8 x R's / B's column: its byte in the quad row's 16-bit word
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
  // Where in the quad a colour projection w (each channel's share of the region's contrast,
  // summing to 1) samples the image, from the quad's centre (px): R and B sit on opposite
  // corners (G1 and G2 on the other two, centred), so an orange ball, seen mostly by its R,
  // is measured at R's pixel, 0.35 px off in x and y.
  void sample_offset(const float w[3], float* dx_px, float* dy_px) const {
    const float rx = r_shift ? 0.5f : -0.5f, ry = r_row ? 0.5f : -0.5f;
    const float bx = b_shift ? 0.5f : -0.5f, by = b_row ? 0.5f : -0.5f;
    *dx_px = w[0] * rx + w[2] * bx;
    *dy_px = w[0] * ry + w[2] * by;
  }
  // Index into the (R, B) pre-test table: if that says no, no green makes the quad the
  // marker's colour (most backgrounds: the marker needs B well below R).
  int pre_key(const uint8_t* c) const { return bins->r_pre[c[o_r]] | bins->b_bin[c[o_b]]; }
  // Whether any of the 16 probes at every second cell of the 32 from `c` passes `f`: each
  // cell's row part is one 16-bit lane, 8 lanes a vector (SSE2, NEON; no look-up), so a
  // background stretch costs a few instructions per probe instead of three look-ups.
  bool any_candidate16(const uint8_t* c, const ProbeFilter& f) const {
    using I16x8 = int16_t __attribute__((vector_size(16)));
    I16x8 hit = {};
#pragma GCC unroll 4
    for (int i = 0; i < 4; ++i) {
      I16x8 rw, bw;
      std::memcpy(&rw, c + r_row + 16 * i, sizeof rw);
      std::memcpy(&bw, c + b_row + 16 * i, sizeof bw);
      const I16x8 r = (rw >> r_shift) & 0xFF, b = (bw >> b_shift) & 0xFF;  // 0..255
      hit |= (r >= f.r_min) & (b * f.k <= r * 32);
    }
    const I16x8 probes = {-1, 0, -1, 0, -1, 0, -1, 0};  // even lanes: the probed cells
    hit &= probes;
    uint64_t h[2];
    std::memcpy(h, &hit, sizeof h);
    return (h[0] | h[1]) != 0;
  }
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
  // Y, U and V are all centred on the block.
  void sample_offset(const float*, float* dx_px, float* dy_px) const { *dx_px = *dy_px = 0; }
  void colour(const uint8_t* c, int out[3]) const {
    const uint8_t* d = c + stride;
    out[0] = c[0] + c[2] + d[0] + d[2];
    out[1] = 2 * (c[1] + d[1]);
    out[2] = 2 * (c[3] + d[3]);
  }
};

// What any_candidate16 tests, for one probe.
inline bool passes(const ProbeFilter& f, int r, int b) {
  return r >= f.r_min && b * f.k <= 32 * r;
}

// The filter for `bins`: over every (R bin, B bin) pair that the (R, B) pre-test table
// `pre_rb` (32 x 32) accepts, the lowest raw R of the R bin and 32 x its ratio to the
// highest raw B of the B bin, floored; so every raw (R, B) the pre-test accepts passes.
inline ProbeFilter probe_filter(const uint8_t* pre_rb, const BalancedBins& bins) {
  int r_lo[32], b_hi[32];
  for (int i = 0; i < 32; ++i) {
    r_lo[i] = 256;
    b_hi[i] = -1;
  }
  for (int v = 255; v >= 0; --v)
    r_lo[bins.r_pre[v] >> 5] = v;
  for (int v = 0; v < 256; ++v)
    b_hi[bins.b_bin[v]] = v;
  int r_min = 256, k = 128;  // r_min 256: nothing passes
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j < 32; ++j) {
      if (!pre_rb[(i << 5) | j] || r_lo[i] > 255 || b_hi[j] < 0) continue;
      r_min = r_min < r_lo[i] ? r_min : r_lo[i];
      if (b_hi[j] > 0 && 32 * r_lo[i] / b_hi[j] < k) k = 32 * r_lo[i] / b_hi[j];
    }
  }
  return {static_cast<int16_t>(r_min), static_cast<int16_t>(k)};
}

inline BayerCells bayer_cells(const ImageView& f, const BalancedBins* bins) {
  BayerCells b{f.data, f.stride, 0, 0, 0, 0, bins};
  bool first_green = true;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const int off = dy * f.stride + dx;
      switch (bayer_channel(f.format, dx, dy)) {
        case 0:
          b.o_r = off;
          b.r_row = dy * f.stride;
          b.r_shift = 8 * dx;
          break;
        case 2:
          b.o_b = off;
          b.b_row = dy * f.stride;
          b.b_shift = 8 * dx;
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
