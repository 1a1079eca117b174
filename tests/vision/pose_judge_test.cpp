// The grid's pose judge (pose_judge.hpp): the follower's own pose step accepts a real
// leader with either "up", and the IMU's gravity rejects the same three markers turned in
// the image as a leader rolled further than it flies.
#include <catch2/catch.hpp>
#include <cmath>

#include "grid_run.hpp"

using namespace tandem;

namespace {

// The three markers turned by `angle_rad` about their mean, in the image.
vision::Detection turned(vision::Detection d, double angle_rad) {
  float mx = 0, my = 0;
  for (const auto& m : d.markers) {
    mx += m.x_px / 3;
    my += m.y_px / 3;
  }
  const float c = float(std::cos(angle_rad)), s = float(std::sin(angle_rad));
  for (auto& m : d.markers) {
    const float dx = m.x_px - mx, dy = m.y_px - my;
    m.x_px = m.bbox_x_px = mx + c * dx - s * dy;
    m.y_px = m.bbox_y_px = my + s * dx + c * dy;
  }
  return d;
}

}  // namespace

TEST_CASE("pose judge: a real leader gives an ok pose, rolled 10 degrees too, 60 degrees not",
          "[vision]") {
  const auto cells = render::scenario_grid_cells();
  const render::GridCell& cell = cells[0];  // azimuth 0 deg: the light from behind the camera
  const uint64_t seed = 20261217ull;
  const render::Scene s = render::grid_scene(render::draw_grid_conditions(cell, seed), seed, true);
  render::Renderer r;
  vision::Detector det(640, 480, vision::ColorLut::from_model(vision::ColorModel{}));
  std::vector<uint8_t> frame(640 * 480);
  const render::GroundTruth t = r.render(s, frame.data(), frame.size());
  const vision::Detection d = det.detect({frame.data(), 640, 480, 640, s.sensor.format});
  REQUIRE(vision_scoring::score(d, t, 0.5).detected);
  vision_scoring::PoseJudge judge;
  const vision_scoring::PoseVerdict real = judge.judge(d, s);
  CHECK(real.ok_mount_up);
  CHECK(real.ok_gravity);  // gravity's sign and frame are right
  CHECK(judge.judge(turned(d, 10 * M_PI / 180), s).ok_gravity);  // a leader rolled 10 deg
  CHECK_FALSE(judge.judge(turned(d, 60 * M_PI / 180), s).ok_gravity);
  CHECK_FALSE(judge.judge(turned(d, -60 * M_PI / 180), s).ok_gravity);
}
