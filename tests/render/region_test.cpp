// Rendering a region: every pixel inside it is bit-identical to the full frame's (far
// field with the blur margins, PSF, per-pixel sensor noise), outside it is 0, and the
// ground truth does not change. The closed-loop simulation relies on this to draw only
// what the detector reads (tests/sim checks the detector's side).
#include <catch2/catch.hpp>

#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"

using namespace tandem;

namespace {

void check_region(render::Scene scene, const Eigen::Vector4i& reg) {
  render::Renderer full_r, part_r;
  render::GroundTruth full_t, part_t;
  const std::vector<uint8_t> full = full_r.render(scene, &full_t);
  scene.region_px = reg;
  const std::vector<uint8_t> part = part_r.render(scene, &part_t);
  REQUIRE(full.size() == part.size());
  const int w = scene.camera.intrinsics().width, h = scene.camera.intrinsics().height;
  const int bpp = vision::bytes_per_pixel(scene.sensor.format);
  const int x0 = std::max(0, reg[0]), y0 = std::max(0, reg[1]);
  const int x1 = std::min(w - 1, reg[2]), y1 = std::min(h - 1, reg[3]);
  const int xe0 = bpp == 2 ? (x0 & ~1) : x0;  // YUYV pairs
  const int xe1 = bpp == 2 ? (x1 | 1) : x1;
  size_t inside = 0, differ = 0, outside_nonzero = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < bpp; ++k) {
        const size_t i = (size_t(y) * size_t(w) + size_t(x)) * size_t(bpp) + size_t(k);
        if (x >= xe0 && x <= xe1 && y >= y0 && y <= y1) {
          ++inside;
          differ += full[i] != part[i];
        } else {
          outside_nonzero += part[i] != 0;
        }
      }
    }
  }
  CHECK(inside > 0);
  CHECK(differ == 0);
  CHECK(outside_nonzero == 0);
  CHECK(part_t.motion_blur_px == full_t.motion_blur_px);
  CHECK(part_t.camera_in_pattern_m == full_t.camera_in_pattern_m);
}

}  // namespace

TEST_CASE("a region render is bit-identical to the full frame inside the region",
          "[render][region]") {
  render::HoverOptions o;
  o.speed_sd_m_s = 0.6;  // strong far-field and marker motion blur
  o.rate_sd_rad_s = 1.0;
  const Eigen::Vector4i regions[] = {
      {200, 150, 420, 330}, {0, 0, 100, 479}, {601, 3, 639, 77}, {-20, 400, 700, 600}};
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    o.format = seed % 3 == 0 ? vision::PixelFormat::Yuyv : vision::PixelFormat::BayerRggb;
    const render::Scene scene = render::hover_scene(seed, o);
    for (const auto& reg : regions) {
      INFO("seed " << seed << " region " << reg.transpose());
      check_region(scene, reg);
    }
  }
}

TEST_CASE("the same scene and seed give the same bytes, region or not", "[render][region]") {
  render::Scene scene = render::hover_scene(3, {});
  scene.region_px = Eigen::Vector4i(100, 100, 300, 300);
  render::Renderer a, b;
  CHECK(a.render(scene, nullptr) == b.render(scene, nullptr));
  scene.seed = 4;  // fresh noise
  CHECK(a.render(scene, nullptr) != b.render(render::hover_scene(3, {}), nullptr));
}
