#include "tandem/vision/white_balance.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/vision/color_lut.hpp"

namespace tandem::vision {

GreyWorld::GreyWorld(const ImageView& f, const WhiteBalanceConfig& cfg)
    : f_(f),
      cfg_(cfg),
      active_(cfg.enabled && is_bayer(f.format) && f.data != nullptr),
      step_(std::max(1, cfg.sample_step_cells)) {
  if (!active_) return;
  bool first_green = true;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const int ch = bayer_channel(f.format, dx, dy);
      const int off = dy * f.stride + dx;
      if (ch == 1 && !first_green) {
        o_g2_ = off;
      } else {
        o_[ch] = off;
        first_green = first_green && ch != 1;
      }
    }
  }
}

void GreyWorld::add_row(int qy) {
  const uint8_t* c = f_.data + size_t(2 * qy) * size_t(f_.stride);
  uint32_t s0 = 0, s1 = 0, s2 = 0;
  int lit = 0;
  const int o_r = o_[0], o_g1 = o_[1], o_b = o_[2], o_g2 = o_g2_, floor = cfg_.lit_floor_dn;
  const int n = (f_.width / 2 + step_ - 1) / step_;
  const size_t advance = size_t(2 * step_);
  for (int i = 0; i < n; ++i, c += advance) {
    const int vr = c[o_r], vg = (c[o_g1] + c[o_g2]) >> 1, vb = c[o_b];
    const int peak = std::max(vr, std::max(vg, vb));
    lit += peak >= floor ? 1 : 0;
    // Without a branch: the detector runs this on every frame.
    const uint32_t keep = peak < 250 ? ~0u : 0u;
    s0 += uint32_t(vr) & keep;
    s1 += uint32_t(vg) & keep;
    s2 += uint32_t(vb) & keep;
  }
  sum_[0] += s0;
  sum_[1] += s1;
  sum_[2] += s2;
  sampled_ += n;
  lit_ += lit;
}

std::optional<WhiteBalanceGains> GreyWorld::gains() const {
  WhiteBalanceGains g;
  if (!cfg_.enabled || !is_bayer(f_.format)) return g;
  if (f_.data == nullptr) return std::nullopt;
  if (sum_[0] < 64 || sum_[1] < 64 || sum_[2] < 64) return std::nullopt;  // too dark to tell
  if (double(lit_) < cfg_.min_lit_fraction * double(sampled_)) return std::nullopt;
  const double lo = 1.0 / cfg_.max_gain, hi = cfg_.max_gain;
  // In steps of 1/128: the tables are rebuilt only when the light changes.
  auto q = [](double v) { return float(std::round(v * 128.0) / 128.0); };
  g.r = q(std::clamp(cfg_.grey_r_over_g * double(sum_[1]) / double(sum_[0]), lo, hi));
  g.b = q(std::clamp(cfg_.grey_b_over_g * double(sum_[1]) / double(sum_[2]), lo, hi));
  return g;
}

std::optional<WhiteBalanceGains> grey_world_gains(const ImageView& f,
                                                  const WhiteBalanceConfig& cfg) {
  GreyWorld gw(f, cfg);
  for (int qy = 0; qy < f.height / 2; ++qy) {
    if (gw.samples_row(qy)) gw.add_row(qy);
  }
  return gw.gains();
}

WhiteBalanceGains held_gains(const std::optional<WhiteBalanceGains>& est,
                             const WhiteBalanceGains& last, const WhiteBalanceConfig& cfg) {
  const bool have_last = last.r > 0.0f;
  if (!est) return have_last ? last : WhiteBalanceGains{};
  const float band = float(cfg.hold_steps) / 128.0f + 1e-6f;  // the gains are multiples of 1/128
  const bool near = std::fabs(est->r - last.r) <= band && std::fabs(est->b - last.b) <= band;
  return have_last && near ? last : *est;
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
