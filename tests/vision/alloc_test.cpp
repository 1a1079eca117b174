// detect() and track() never touch the heap: this binary replaces the global operator new
// and counts calls made while a frame is being processed.
#include <catch2/catch.hpp>

#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"
#include "tandem/test/alloc_counter.hpp"
#include "tandem/vision/detector.hpp"

using tandem::test::g_allocations;

using namespace tandem;

TEST_CASE("no heap allocation per frame, full scan or tracking, Bayer or YUYV", "[vision]") {
  render::Renderer r;
  render::HoverOptions o;
  o.clutter = 20;
  std::vector<std::vector<uint8_t>> bayer, yuyv;
  const render::HoverSequence seq(5, o);
  for (int k = 0; k < 20; ++k)
    bayer.push_back(r.render(seq.frame(k), nullptr));
  o.format = vision::PixelFormat::Yuyv;
  for (uint64_t s = 1; s <= 5; ++s)
    yuyv.push_back(r.render(render::hover_scene(s, o), nullptr));
  vision::Detector det(640, 480, vision::ColorLut::from_model(vision::ColorModel{}));
  vision::Detection prev;
  int found = 0;
  tandem::test::g_count_allocations = true;
  for (const auto& f : bayer) {
    found += det.detect({f.data(), 640, 480, 640, vision::PixelFormat::BayerRggb}).count;
    const vision::Detection& t =
        det.track({f.data(), 640, 480, 640, vision::PixelFormat::BayerRggb}, prev);
    found += t.count;
    prev = t;
  }
  for (const auto& f : yuyv)
    found += det.detect({f.data(), 640, 480, 1280, vision::PixelFormat::Yuyv}).count;
  tandem::test::g_count_allocations = false;
  CHECK(g_allocations == 0);
  CHECK(found == 3 * (2 * 20 + 5));  // and it did find the balls meanwhile
}
