// Per-frame white balance for the colour look-up (docs/vision.md §1.2): the light's colour
// (a 3000 K lamp against 6500 K daylight moves raw R/G by 1.6x and B/G by 2.3x) moves the
// balls' raw hue across the colour model's box, so R and B are scaled first until the
// frame's grey world (mean R/G and B/G of a sparse sample of its cells) is the reference
// scene's. Cheap (a few hundred cells) and from rows the probe scan reads anyway.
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
};

struct WhiteBalanceGains {
  float r = 1.0f, b = 1.0f;  // multiply raw R and B by these (G stays)
};

// Grey world of a Bayer frame: sums over every sample_step_cells-th quad in x and y,
// leaving out quads with a channel at 250 DN or above (clipped: their colour is not the
// light's). Identity gains for YUYV (already balanced by the camera) or when disabled;
// nothing when the sample cannot tell (too dark, or less than min_lit_fraction lit).
std::optional<WhiteBalanceGains> grey_world_gains(const ImageView& frame,
                                                  const WhiteBalanceConfig& cfg);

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
