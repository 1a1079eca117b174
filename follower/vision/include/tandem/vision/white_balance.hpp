// Per-frame white balance for the colour look-up (docs/vision.md §1.2): the light's colour
// (a 3000 K lamp against 6500 K daylight moves raw R/G by 1.6x and B/G by 2.3x) moves the
// balls' raw hue across the colour model's box, so R and B are scaled first until the
// frame's grey world (mean R/G and B/G of a sparse sample of its cells) is the reference
// scene's. Cheap (1 200 cells), taken by the detector's scan from probe rows it reads anyway.
#pragma once

#include <stdint.h>

#include <array>
#include <optional>

#include "tandem/vision/pixel_format.hpp"

namespace tandem::vision {

struct WhiteBalanceConfig {
  bool enabled = true;  // false: the LUT sees raw camera RGB
  // The reference grey world: mean R/G and B/G (raw DN, quads) of the scene the colour
  // model was tuned on (the renderer's reference room under its neutral 5000 K light).
  double grey_r_over_g = 0.77;
  double grey_b_over_g = 0.63;
  double max_gain = 2.5;      // gains clamped to [1 / max_gain, max_gain]
  int sample_step_cells = 8;  // sample every 8th cell in x and y (a probe row's subset)
  // A frame tells the light only when most of it is lit: at least this fraction of the
  // sampled quads must have a channel >= lit_floor_dn (a dark frame, or a simulation's
  // region-only frame with black around the leader, keeps the previous gains).
  double min_lit_fraction = 0.5;
  int lit_floor_dn = 4;
  // The last gains are kept while a new estimate is within this many steps of 1/128 of
  // them: a scene moving under one light flickers by one step from frame to frame, and a
  // change of gains costs the detector a second scan.
  int hold_steps = 1;
};

struct WhiteBalanceGains {
  float r = 1.0f, b = 1.0f;  // multiply raw R and B by these (G stays)
};

// The grey world of a Bayer frame, taken one cell row at a time so that the detector's scan
// can take it from each probe row as it reads it (docs/vision.md §1.3): sums over every
// sample_step_cells-th quad in x and y, leaving out quads with a channel at 250 DN or above
// (clipped: their colour is not the light's).
class GreyWorld {
 public:
  GreyWorld(const ImageView& frame, const WhiteBalanceConfig& cfg);
  // Whether cell row qy holds samples (every sample_step_cells-th row from 0).
  bool samples_row(int qy) const { return active_ && qy % step_ == 0; }
  // Adds the samples of cell row qy (reads its two pixel rows).
  void add_row(int qy);
  // Identity for YUYV (already balanced by the camera) or when disabled; nothing when the
  // samples cannot tell (too dark, or less than min_lit_fraction lit).
  std::optional<WhiteBalanceGains> gains() const;

 private:
  ImageView f_;
  WhiteBalanceConfig cfg_;
  bool active_;  // a Bayer frame with the balance enabled
  int step_;
  int o_[3] = {0, 0, 0}, o_g2_ = 0;  // byte offsets of R, G1, B and G2 inside a quad
  uint32_t sum_[3] = {0, 0, 0};
  int sampled_ = 0, lit_ = 0;
};

// The grey world of the whole frame at once (GreyWorld over every sampled row).
std::optional<WhiteBalanceGains> grey_world_gains(const ImageView& frame,
                                                  const WhiteBalanceConfig& cfg);

// The gains a frame is classified with: the estimate, unless it is within hold_steps of
// `last` or there is none (a frame that cannot tell: dark, or mostly black as a
// simulation's region-only frame; the light changes over seconds, not frames); then
// `last`, or identity when there is no last (last.r == 0).
WhiteBalanceGains held_gains(const std::optional<WhiteBalanceGains>& estimate,
                             const WhiteBalanceGains& last, const WhiteBalanceConfig& cfg);

// 8-bit value -> the value scaled by `gain`, rounded and clipped to 255.
std::array<uint8_t, 256> scaled_values(float gain);

// The gains as the detector's look-up tables: raw value -> ColorLut bin of the balanced
// value, R pre-shifted into its place in a LUT index and in the (R, B) pre-test index.
struct BalancedBins {
  uint16_t r_index[256];                // bin(gain_r * R) << 10
  uint16_t r_pre[256];                  // bin(gain_r * R) << 5
  uint8_t b_bin[256];                   // bin(gain_b * B)
  WhiteBalanceGains gains{0.0f, 0.0f};  // the gains the tables hold (0: none yet)
};
// Fills *out for `g` (nothing to do when it already holds them).
void balanced_bins(const WhiteBalanceGains& g, BalancedBins* out);

}  // namespace tandem::vision
