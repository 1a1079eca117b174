// The probe loop's vector pre-filter (follower/vision/src/cells.hpp): a superset of the exact
// (R, B) pre-test at any white balance, and the vector form deciding as the scalar one, so
// the scan's probe decisions are those of the plain loop (docs/vision.md §1.3).
#include <stdint.h>

#include <catch2/catch.hpp>
#include <vector>

#include "../../follower/vision/src/cells.hpp"
#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/color_model.hpp"
#include "tandem/vision/white_balance.hpp"

using namespace tandem::vision;

namespace {

// The detector's (R bin, B bin) pre-test table: some G bin makes the quad the marker's.
std::vector<uint8_t> pre_table(const ColorLut& lut) {
  std::vector<uint8_t> pre(32 * 32, 0);
  for (int i = 0; i < ColorLut::kSize; ++i) {
    if (lut[i] == ColorLut::kMarker) pre[size_t(((i >> 10) << 5) | (i & 31))] = 1;
  }
  return pre;
}

}  // namespace

TEST_CASE("probe filter passes every raw (R, B) the pre-test accepts, at any gains",
          "[vision][probe]") {
  const std::vector<uint8_t> pre = pre_table(ColorLut::from_model(ColorModel{}));
  for (const float gr : {0.4f, 0.7f, 1.0f, 1.6f, 2.5f}) {
    for (const float gb : {0.4f, 0.8f, 1.0f, 1.9f, 2.5f}) {
      BalancedBins bins{};
      balanced_bins({gr, gb}, &bins);
      const detail::ProbeFilter f = detail::probe_filter(pre.data(), bins);
      int accepted = 0, passed = 0, missed = 0;
      for (int r = 0; r < 256; ++r) {
        for (int b = 0; b < 256; ++b) {
          const bool exact = pre[size_t(bins.r_pre[r] | bins.b_bin[b])] != 0;
          const bool fast = detail::passes(f, r, b);
          accepted += exact;
          passed += fast;
          missed += exact && !fast;
        }
      }
      INFO("gains " << gr << ", " << gb << ": r_min " << f.r_min << ", k " << f.k);
      CHECK(accepted > 0);
      CHECK(missed == 0);
      CHECK(passed <= 4 * accepted);  // little more than the pre-test: it pays (1.1-3.4x here)
    }
  }
}

TEST_CASE("probe filter: 16 probes in vectors decide as one at a time", "[vision][probe]") {
  const detail::ProbeFilter f{40, 70};
  for (const PixelFormat fmt : {PixelFormat::BayerRggb, PixelFormat::BayerBggr,
                                PixelFormat::BayerGrbg, PixelFormat::BayerGbrg}) {
    // Two pixel rows of 64 cells (odd stride: the offsets must not assume an even one).
    const int stride = 129;
    std::vector<uint8_t> px(size_t(2 * stride), 0);
    BalancedBins bins{};
    const ImageView view{px.data(), 128, 2, stride, fmt};
    const detail::BayerCells cells = detail::bayer_cells(view, &bins);
    uint32_t rng = 12345;
    for (int trial = 0; trial < 4000; ++trial) {
      std::fill(px.begin(), px.end(), uint8_t{0});
      // One cell of the 32 from cell 16 gets a colour; the rest stay black (rejected).
      rng = rng * 1664525u + 1013904223u;
      const int cell = 16 + int(rng >> 27);
      const int r = int((rng >> 8) & 255), b = int((rng >> 16) & 255);
      uint8_t* q = px.data() + 2 * cell;
      q[cells.o_r] = uint8_t(r);
      q[cells.o_b] = uint8_t(b);
      const bool expect = (cell - 16) % 2 == 0 && detail::passes(f, r, b);
      INFO("format " << int(fmt) << ", cell " << cell << ", R " << r << ", B " << b);
      REQUIRE(cells.any_candidate16(cells.cell(16, 0), f) == expect);
    }
  }
}
