// Detection rate, false positives and centre errors on rendered frames: the reference
// camera (f = 600 px, k1 = -0.36, read noise 0.5 DN, optical blur sigma 1-2 px), the
// follower hovering behind the leader with small relative motion, clutter in the room.
// A fixed-seed sample of what bench_vision runs on 10 000 frames.
#include <catch2/catch.hpp>
#include <cstdio>

#include "scoring.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"
#include "tandem/vision/detector.hpp"

using namespace tandem;
using vision_scoring::ErrorStats;

TEST_CASE("hovering 0.5-3 m: detection rate >= 99.5 %, centre errors bounded", "[vision]") {
  vision::Detector det(640, 480, vision::ColorLut::from_model(vision::ColorModel{}));
  render::Renderer r;
  std::vector<uint8_t> frame(640 * 480);
  constexpr int kBins = 5, kPerBin = 60;
  int detected = 0, total = 0;
  ErrorStats sub_all, bbox_all, centre_all;
  std::printf("distance   detected   sub-px RMS  bbox RMS  (px)\n");
  for (int bin = 0; bin < kBins; ++bin) {
    ErrorStats sub, bbox;
    int ok = 0;
    for (int i = 0; i < kPerBin; ++i) {
      render::HoverOptions o;
      o.distance_m = 0.5 + 0.5 * bin + 0.5 * (i + 0.5) / kPerBin;
      const render::Scene s = render::hover_scene(100000 + uint64_t(bin * kPerBin + i), o);
      const render::GroundTruth t = r.render(s, frame.data(), frame.size());
      const auto sc =
          vision_scoring::score(det.detect({frame.data(), 640, 480, 640, s.sensor.format}), t);
      ++total;
      if (!sc.detected) continue;
      ++ok;
      for (int k = 0; k < 3; ++k) {
        sub.add(sc.sub_px[k]);
        bbox.add(sc.bbox_px[k]);
        sub_all.add(sc.sub_px[k]);
        bbox_all.add(sc.bbox_px[k]);
        centre_all.add(sc.sub_vs_centre_px[k]);
      }
    }
    detected += ok;
    std::printf("%.1f-%.1f m  %3d / %d   %.3f       %.3f\n", 0.5 + 0.5 * bin, 1.0 + 0.5 * bin, ok,
                kPerBin, sub.rms(), bbox.rms());
    CHECK(ok >= kPerBin - 1);
  }
  std::printf(
      "all        %3d / %d  %.3f (max %.2f)  %.3f (max %.2f); sub-px vs sphere centre %.3f\n",
      detected, total, sub_all.rms(), sub_all.max, bbox_all.rms(), bbox_all.max, centre_all.rms());
  CHECK(double(detected) / total >= 0.995);
  // The sub-pixel centre is several times better than the paper's bounding-box centre.
  CHECK(sub_all.rms() < 0.4);
  CHECK(sub_all.max < 1.6);
  CHECK(bbox_all.rms() < 1.6);
  CHECK(sub_all.rms() < 0.4 * bbox_all.rms());
  // With the reference lens the image centre of a ball and its projected centre nearly
  // coincide (tests/render: the lens cancels most of the sphere bias).
  CHECK(centre_all.rms() < sub_all.rms() + 0.05);
}

TEST_CASE("clutter without the pattern: no frame claims the marker", "[vision]") {
  vision::Detector det(640, 480, vision::ColorLut::from_model(vision::ColorModel{}));
  render::Renderer r;
  std::vector<uint8_t> frame(640 * 480);
  int claimed = 0, any_marker = 0;
  constexpr int kFrames = 300;
  for (int i = 0; i < kFrames; ++i) {
    render::HoverOptions o;
    o.pattern = false;
    o.distance_m = 0.5 + 2.5 * (i + 0.5) / kFrames;
    const render::Scene s = render::hover_scene(200000 + uint64_t(i), o);
    const render::GroundTruth t = r.render(s, frame.data(), frame.size());
    const auto& d = det.detect({frame.data(), 640, 480, 640, s.sensor.format});
    claimed += vision_scoring::score(d, t).claimed ? 1 : 0;
    any_marker += d.count > 0 ? 1 : 0;
  }
  std::printf("no pattern: %d / %d frames claim the marker; %d have some round region\n", claimed,
              kFrames, any_marker);
  CHECK(claimed == 0);
}
