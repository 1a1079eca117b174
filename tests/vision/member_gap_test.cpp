// The gap test of the triple (DetectorConfig::max_gap_fill, docs/vision.md §1.7): pieces
// of one clutter rod are rejected, a pattern seen before a red strip or board is still found.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "grid_frame.hpp"
#include "scoring.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenario_grid.hpp"
#include "tandem/vision/detector.hpp"

using namespace tandem;
using vision::DetectionStatus;
using vision::Detector;
using vision::DetectorConfig;
using vision_testing::Frame;
using vision_testing::grid_case;
using vision_testing::model_lut;
using vision_testing::render_frame;

namespace {

// A flat rectangle behind the pattern, facing the camera: centred `behind_m` beyond the
// point `at_world` on the camera's ray through it, long along `along_world` (made
// perpendicular to the ray), half sizes as seen at `at_world` (m).
render::ClutterObject board_behind(const render::Scene& s, const Eigen::Vector3d& at_world,
                                   const Eigen::Vector3d& along_world, double half_u_m,
                                   double half_v_m, double behind_m, const render::Albedo& a) {
  const Eigen::Vector3d cam = s.world_from_camera.translation();
  const Eigen::Vector3d ray = (at_world - cam).normalized();
  const double d = (at_world - cam).norm();
  const double k = (d + behind_m) / d;  // the same image size farther away
  render::ClutterObject o;
  o.shape = render::ClutterShape::Rectangle;
  o.centre_world = cam + ray * (d + behind_m);
  o.normal_world = -ray;
  o.u_world = (along_world - along_world.dot(ray) * ray).normalized();
  o.size_u_m = k * half_u_m;
  o.size_v_m = k * half_v_m;
  o.albedo = a;
  return o;
}

// The balls' centres in the world: left, middle, right.
void balls_world(const render::Scene& s, Eigen::Vector3d out[3]) {
  const auto& p = s.pattern;
  const Eigen::Vector3d pat[3] = {p.left, p.middle, p.right};
  for (int i = 0; i < 3; ++i)
    out[i] = s.world_from_leader * (p.leader_from_pattern * pat[i]);
}

}  // namespace

TEST_CASE("pieces of one clutter rod: the gap test rejects the triple", "[vision]") {
  // Pattern-free scenario-grid frames whose false positive had two or three members on one
  // dim rod (docs/vision.md §1.7): claimed without the gap test, not with it.
  const struct {
    int cell;
    uint64_t seed;
  } cases[] = {{6, 15006500590ull}, {19, 15019500926ull}, {28, 12028500222ull}};
  render::Renderer r;
  Frame f;
  DetectorConfig without;
  without.max_gap_fill = 0;
  Detector loose(640, 480, model_lut(), without), all(640, 480, model_lut());
  for (const auto& c : cases) {
    render_frame(grid_case(c.cell, c.seed, false), &r, &f);
    INFO("cell " << c.cell << " seed " << c.seed);
    CHECK(loose.detect(f.view).status != DetectionStatus::TooFew);  // ok or ambiguous
    CHECK(all.detect(f.view).status == DetectionStatus::TooFew);
  }
}

TEST_CASE("a pattern before a red strip or a board: the gap test keeps it", "[vision]") {
  // Scenario-grid frames with the pattern and a flat clutter object 0.3 m behind it: a red
  // strip behind the gap of the middle and left balls (its colour lies along the line
  // from the background to the balls' orange, but off it: without max_gap_off the
  // triple is rejected), or a red board behind all three (the balls' background
  // rings see the board too).
  const render::Albedo red{0.5, 0.06, 0.05}, dark_red{0.25, 0.04, 0.04};
  const struct {
    int cell;
    uint64_t seed;
    bool strip;
    render::Albedo colour;
  } cases[] = {{0, 7300000000ull, true, red},
               {0, 7300000003ull, true, dark_red},
               {8, 7308000004ull, true, red},
               {0, 7300000001ull, false, red}};
  render::Renderer r;
  Frame f;
  DetectorConfig no_off;
  no_off.max_gap_off = 1e9;
  Detector all(640, 480, model_lut()), along_only(640, 480, model_lut(), no_off);
  for (const auto& c : cases) {
    render::Scene s = grid_case(c.cell, c.seed, true);
    Eigen::Vector3d b[3];
    balls_world(s, b);
    const double rb = s.pattern.ball_radius_m;
    const double half_len = (b[1] - b[0]).norm() / 2 - 2.5 * rb;  // 1.5 radii from each rim
    s.extra_clutter.push_back(
        c.strip ? board_behind(s, (b[0] + b[1]) / 2, b[1] - b[0], half_len, rb, 0.3, c.colour)
                : board_behind(s, (b[0] + b[2]) / 2, b[2] - b[0], 0.25, 0.15, 0.3, c.colour));
    render_frame(s, &r, &f);
    INFO("cell " << c.cell << " seed " << c.seed << (c.strip ? " strip" : " board"));
    CHECK(vision_scoring::score(all.detect(f.view), f.truth, 0.5).detected);
    if (c.strip)
      CHECK_FALSE(vision_scoring::score(along_only.detect(f.view), f.truth, 0.5).detected);
  }
}
