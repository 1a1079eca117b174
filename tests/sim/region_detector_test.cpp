// The simulation draws only the detector's region while it tracks: over a moving 60 Hz
// sequence the detector, tracking from its previous result, reports exactly the same
// markers on the region frame as on the full frame, and never needs a pixel outside it.
#include <catch2/catch.hpp>

#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"
#include "tandem/sim/camera_view.hpp"
#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/detector.hpp"

using namespace tandem;

TEST_CASE("the detector sees the same pixels in a region frame as in the full frame",
          "[sim][region]") {
  render::HoverOptions o;
  o.speed_sd_m_s = 0.3;
  o.rate_sd_rad_s = 0.5;
  o.clutter = 8;
  const render::HoverSequence seq(5, o);
  const auto& k = o.camera.intrinsics();
  const vision::ColorLut lut = vision::ColorLut::from_model(vision::ColorModel{});
  vision::DetectorConfig dc;
  // Fixed gains: this test compares the pixels the scan sees. (A region frame, mostly
  // black, keeps the detector's last gains: tests/vision/white_balance_test.cpp.)
  dc.white_balance.enabled = false;
  vision::Detector full_d(k.width, k.height, lut, dc), part_d(k.width, k.height, lut, dc);
  render::Renderer full_r, part_r;
  vision::Detection prev;
  int tracked = 0, compared = 0;
  for (int i = 0; i < 240; ++i) {
    render::Scene scene = seq.frame(i);
    const std::vector<uint8_t> full = full_r.render(scene, nullptr);
    const vision::ImageView fv{full.data(), k.width, k.height, k.width, scene.sensor.format};
    const vision::Detection df = full_d.track(fv, prev);
    if (prev.count == 3) {
      const Eigen::Vector4i reg = sim::detail::detector_region(scene, prev, dc);
      REQUIRE(reg[0] <= reg[2]);
      scene.region_px = reg;
      const std::vector<uint8_t> part = part_r.render(scene, nullptr);
      const vision::ImageView pv{part.data(), k.width, k.height, k.width, scene.sensor.format};
      const vision::Detection dp = part_d.track(pv, prev);
      ++compared;
      INFO("frame " << i);
      CHECK(dp.status == df.status);
      REQUIRE(dp.count == df.count);
      CHECK(dp.tracked == df.tracked);
      for (int m = 0; m < df.count; ++m) {
        CHECK(dp.markers[size_t(m)].x_px == df.markers[size_t(m)].x_px);
        CHECK(dp.markers[size_t(m)].y_px == df.markers[size_t(m)].y_px);
        CHECK(dp.markers[size_t(m)].radius_px == df.markers[size_t(m)].radius_px);
      }
      tracked += df.tracked ? 1 : 0;
      // Every pixel of the region is the full frame's.
      size_t differ = 0;
      for (int y = reg[1]; y <= reg[3]; ++y)
        for (int x = reg[0]; x <= reg[2]; ++x)
          differ += full[size_t(y) * size_t(k.width) + size_t(x)] !=
                    part[size_t(y) * size_t(k.width) + size_t(x)];
      CHECK(differ == 0);
    }
    prev = df;
  }
  CHECK(compared > 200);
  CHECK(tracked > 200);
}
