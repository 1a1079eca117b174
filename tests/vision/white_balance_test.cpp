// The per-frame grey-world white balance (docs/vision.md §1.2): gains that bring a
// frame's grey world to the reference, and no new estimate from a frame that cannot tell.
#include <stdint.h>

#include <catch2/catch.hpp>
#include <vector>

#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/color_model.hpp"
#include "tandem/vision/detector.hpp"
#include "tandem/vision/white_balance.hpp"

using namespace tandem::vision;

namespace {

constexpr int kW = 640, kH = 480;

// An RGGB frame of one colour; `lit_rows` rows from the top lit, the rest black (as a
// simulation's region-only frame around the leader).
std::vector<uint8_t> flat_rggb(int r, int g, int b, int lit_rows = kH) {
  std::vector<uint8_t> px(size_t(kW) * kH, 0);
  for (int y = 0; y < lit_rows; ++y) {
    for (int x = 0; x < kW; ++x) {
      const bool ey = y % 2 == 0, ex = x % 2 == 0;
      px[size_t(y) * kW + size_t(x)] = uint8_t(ey && ex ? r : (!ey && !ex ? b : g));
    }
  }
  return px;
}

ImageView view(const std::vector<uint8_t>& px) {
  return ImageView{px.data(), kW, kH, kW, PixelFormat::BayerRggb};
}

}  // namespace

TEST_CASE("grey world: a warm frame gets the gains that bring it to the reference") {
  const WhiteBalanceConfig cfg;
  // Reference grey: R/G 0.77, B/G 0.63. A 3000 K-like frame: R/G 1.2, B/G 0.3.
  const auto px = flat_rggb(120, 100, 30);
  const auto g = grey_world_gains(view(px), cfg);
  REQUIRE(g.has_value());
  CHECK(g->r == Approx(0.77 / 1.2).margin(1.0 / 128));
  CHECK(g->b == Approx(0.63 / 0.3).margin(1.0 / 128));
}

TEST_CASE("grey world: a mostly black or dark frame gives no estimate, disabled gives identity") {
  WhiteBalanceConfig cfg;
  CHECK_FALSE(grey_world_gains(view(flat_rggb(120, 100, 30, kH / 4)), cfg).has_value());
  CHECK_FALSE(grey_world_gains(view(flat_rggb(1, 1, 1)), cfg).has_value());
  CHECK(grey_world_gains(view(flat_rggb(120, 100, 30, kH * 3 / 4)), cfg).has_value());
  cfg.enabled = false;
  const auto g = grey_world_gains(view(flat_rggb(120, 100, 30)), cfg);
  REQUIRE(g.has_value());
  CHECK(g->r == 1.0f);
  CHECK(g->b == 1.0f);
}

TEST_CASE("the detector keeps the last gains on a frame that cannot tell the light") {
  const ColorLut lut = ColorLut::from_model(ColorModel{});
  Detector d(kW, kH, lut, DetectorConfig{});
  const auto warm = flat_rggb(120, 100, 30);
  const float r = d.detect(view(warm)).gain_r, b = d.detect(view(warm)).gain_b;
  CHECK(r < 0.9f);
  CHECK(b > 1.5f);
  const auto region = flat_rggb(60, 100, 60, kH / 5);  // another colour, mostly black
  const Detection& det = d.detect(view(region));
  CHECK(det.gain_r == r);
  CHECK(det.gain_b == b);
  Detector fresh(kW, kH, lut, DetectorConfig{});
  CHECK(fresh.detect(view(region)).gain_r == 1.0f);  // nothing known yet: identity
}

TEST_CASE("the gains are held while the estimate stays within hold_steps of them") {
  const WhiteBalanceConfig cfg;  // hold_steps 1: one step of 1/128
  const WhiteBalanceGains last{0.75f, 2.0f}, none{0.0f, 0.0f};
  const auto held = [&](float r, float b, const WhiteBalanceGains& l) {
    return held_gains(WhiteBalanceGains{r, b}, l, cfg);
  };
  CHECK(held(0.75f + 1.0f / 128, 2.0f - 1.0f / 128, last).r == 0.75f);  // flicker: kept
  CHECK(held(0.75f + 2.0f / 128, 2.0f, last).r == 0.75f + 2.0f / 128);  // a new light
  CHECK(held(0.75f, 2.0f + 2.0f / 128, last).b == 2.0f + 2.0f / 128);
  CHECK(held(0.8f, 1.9f, none).r == 0.8f);               // nothing to hold yet
  CHECK(held_gains(std::nullopt, last, cfg).b == 2.0f);  // cannot tell: the last
  CHECK(held_gains(std::nullopt, none, cfg).r == 1.0f);  // nor any before: identity
}

TEST_CASE("the detector's grey world is the frame's own, taken during its scan") {
  // Two lights in turn: each frame is classified with its own gains (a second scan when
  // they move), so a detector that saw the other light first reports the same gains as a
  // fresh one.
  const ColorLut lut = ColorLut::from_model(ColorModel{});
  Detector d(kW, kH, lut, DetectorConfig{});
  const auto warm = flat_rggb(120, 100, 30), cool = flat_rggb(60, 100, 90);
  const Detection a = d.detect(view(warm));
  CHECK(a.rebalanced);  // identity before: a second scan
  const Detection b = d.detect(view(cool));
  CHECK(b.rebalanced);
  CHECK(d.detect(view(cool)).rebalanced == false);  // the same light: one scan
  Detector fresh(kW, kH, lut, DetectorConfig{});
  const Detection c = fresh.detect(view(cool));
  CHECK(b.gain_r == c.gain_r);
  CHECK(b.gain_b == c.gain_b);
  CHECK(a.gain_r != b.gain_r);
  const auto g = grey_world_gains(view(cool), WhiteBalanceConfig{});
  REQUIRE(g.has_value());
  CHECK(c.gain_r == g->r);
  CHECK(c.gain_b == g->b);
}
