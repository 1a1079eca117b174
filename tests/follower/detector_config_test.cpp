// detector_config_for: the detector's triangle tests follow the marker the pose step is
// given, and the follower's pipeline finds a marker of other balls or another triangle.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "tandem/follower/detector_config.hpp"
#include "tandem/follower/frame_pipeline.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"

using namespace tandem;

namespace {
// 30 mm balls, the outer ones 32 cm apart, the middle one 12 cm nearer the follower.
geometry::MarkerPattern larger_marker() {
  geometry::MarkerPattern p = geometry::MarkerPattern::paper();
  p.left = {0.0, -0.16, 0.0};
  p.right = {0.0, 0.16, 0.0};
  p.middle = {0.12, 0.0, 0.0};
  p.ball_radius_m = 0.015;
  return p;
}
}  // namespace

TEST_CASE("detector config: the paper's marker keeps the limits, others scale them",
          "[follower][pipeline]") {
  const camera::CameraModel cam = camera::CameraModel::reference();
  const vision::DetectorConfig base;
  const vision::DetectorConfig paper =
      follower::detector_config_for(cam, geometry::MarkerPattern::paper());
  CHECK(paper.pattern.baseline_radii == base.pattern.baseline_radii);
  CHECK(paper.pattern.offset_radii == base.pattern.offset_radii);
  CHECK(paper.max_spread_radii == base.max_spread_radii);
  CHECK(paper.min_spread_radii == base.min_spread_radii);
  CHECK(paper.max_middle_offset == base.max_middle_offset);
  CHECK(paper.focal_length_px == Approx(0.5 * (cam.intrinsics().fx + cam.intrinsics().fy)));

  const vision::DetectorConfig big = follower::detector_config_for(cam, larger_marker());
  CHECK(big.pattern.baseline_radii == Approx(0.32 / 0.015));
  CHECK(big.pattern.offset_radii == Approx(0.12 / 0.015));
  CHECK(big.max_spread_radii == Approx(base.max_spread_radii * (0.32 / 0.015) / 11.0));
  CHECK(big.min_spread_radii == Approx(base.min_spread_radii * (0.32 / 0.015) / 11.0));
  CHECK(big.max_middle_offset == Approx(base.max_middle_offset * (0.12 / 0.32) / (0.10 / 0.22)));

  geometry::MarkerPattern flipped = geometry::MarkerPattern::paper();
  flipped.middle.x() = -0.10;  // the middle ball farther than the outer ones
  const vision::DetectorConfig far = follower::detector_config_for(cam, flipped);
  CHECK(far.pattern.offset_radii == Approx(-5.0));
  CHECK(far.max_spread_radii == Approx(base.max_spread_radii));
  CHECK(far.max_middle_offset == Approx(base.max_middle_offset));

  geometry::MarkerPattern upright = geometry::MarkerPattern::paper();
  upright.middle = {0.0, 0.0, 0.10};  // above the outer balls, not nearer
  CHECK_THROWS_AS(follower::detector_config_for(cam, upright), std::invalid_argument);
  geometry::MarkerPattern none = geometry::MarkerPattern::paper();
  none.ball_radius_m = 0;
  CHECK_THROWS_AS(follower::detector_config_for(cam, none), std::invalid_argument);
}

TEST_CASE("pipeline: a marker of 30 mm balls in a 32 cm triangle is found with its own pattern",
          "[follower][pipeline]") {
  follower::PipelineConfig config;
  config.pattern = larger_marker();
  follower::FramePipeline pipeline(config);
  // The same frames through a detector with the paper triangle's limits.
  vision::Detector paper(640, 480, config.lut);
  render::Renderer renderer;
  std::vector<uint8_t> pixels(640u * 480u);
  int frames = 0, ok = 0, paper_found = 0;
  double worst_m = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    render::HoverOptions o;
    o.distance_m = 1.0 + 0.2 * double(seed % 6);  // 1.0-2.0 m
    render::Scene s = render::hover_scene(seed, o);
    s.pattern = config.pattern;
    const render::GroundTruth t = renderer.render(s, pixels.data(), pixels.size());
    if (t.visible_balls() < 3) continue;
    ++frames;
    const vision::ImageView view{pixels.data(), 640, 480, 640, s.sensor.format};
    const vision::Detection& d = paper.detect(view);
    paper_found += d.count == 3 && d.status == vision::DetectionStatus::Ok ? 1 : 0;
    const follower::FramePipelineResult& r = pipeline.process(view, seed * 16667);
    if (r.status != follower::FrameStatus::Ok) continue;
    ++ok;
    worst_m = std::max(worst_m, (r.follower_in_pattern_m - t.follower_in_pattern_m).norm());
  }
  REQUIRE(frames >= 10);
  CHECK(ok >= frames - 1);
  CHECK(worst_m < 0.05);
  // Before the detector was given the marker: its spread limit (14 radii) is under this
  // triangle's 21 radii, so it found none of them head-on.
  CHECK(paper_found <= 2);
}
