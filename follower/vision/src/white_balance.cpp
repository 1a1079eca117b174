#include "tandem/vision/white_balance.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/vision/color_lut.hpp"

namespace tandem::vision {

std::optional<WhiteBalanceGains> grey_world_gains(const ImageView& f,
                                                  const WhiteBalanceConfig& cfg) {
  WhiteBalanceGains g;
  if (!cfg.enabled || !is_bayer(f.format)) return g;
  if (f.data == nullptr) return std::nullopt;
  int o[3] = {0, 0, 0}, o_g2 = 0;  // byte offsets of R, G1, B and G2 inside a quad
  bool first_green = true;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const int ch = bayer_channel(f.format, dx, dy);
      const int off = dy * f.stride + dx;
      if (ch == 1 && !first_green) {
        o_g2 = off;
      } else {
        o[ch] = off;
        first_green = first_green && ch != 1;
      }
    }
  }
  const int step = std::max(1, cfg.sample_step_cells);
  uint32_t sum[3] = {0, 0, 0};
  int sampled = 0, lit = 0;
  for (int qy = 0; qy < f.height / 2; qy += step) {
    const uint8_t* row = f.data + size_t(2 * qy) * size_t(f.stride);
    for (int qx = 0; qx < f.width / 2; qx += step) {
      const uint8_t* c = row + 2 * qx;
      const int vr = c[o[0]], vg = (c[o[1]] + c[o_g2]) >> 1, vb = c[o[2]];
      const int peak = std::max({vr, vg, vb});
      ++sampled;
      lit += peak >= cfg.lit_floor_dn;
      if (peak >= 250) continue;
      sum[0] += uint32_t(vr);
      sum[1] += uint32_t(vg);
      sum[2] += uint32_t(vb);
    }
  }
  if (sum[0] < 64 || sum[1] < 64 || sum[2] < 64) return std::nullopt;  // too dark to tell
  if (double(lit) < cfg.min_lit_fraction * double(sampled)) return std::nullopt;
  const double lo = 1.0 / cfg.max_gain, hi = cfg.max_gain;
  // In steps of 1/128: the tables are rebuilt only when the light changes.
  auto q = [](double v) { return float(std::round(v * 128.0) / 128.0); };
  g.r = q(std::clamp(cfg.grey_r_over_g * double(sum[1]) / double(sum[0]), lo, hi));
  g.b = q(std::clamp(cfg.grey_b_over_g * double(sum[1]) / double(sum[2]), lo, hi));
  return g;
}

std::array<uint8_t, 256> scaled_values(float gain) {
  std::array<uint8_t, 256> t{};
  for (int v = 0; v < 256; ++v)
    t[size_t(v)] = uint8_t(std::min(255L, std::lround(double(v) * double(gain))));
  return t;
}

void balanced_bins(const WhiteBalanceGains& g, BalancedBins* out) {
  if (out->gains.r == g.r && out->gains.b == g.b) return;
  const std::array<uint8_t, 256> r = scaled_values(g.r), b = scaled_values(g.b);
  for (size_t v = 0; v < 256; ++v) {
    const uint16_t rb = ColorLut::kBin[r[v]];
    out->r_index[v] = uint16_t(rb << 10);
    out->r_pre[v] = uint16_t(rb << 5);
    out->b_bin[v] = ColorLut::kBin[b[v]];
  }
  out->gains = g;
}

}  // namespace tandem::vision
