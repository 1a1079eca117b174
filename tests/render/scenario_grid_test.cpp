// The scenario grid's factors do what they say (render/scenario_grid.hpp).
#include <catch2/catch.hpp>

#include "tandem/render/renderer.hpp"
#include "tandem/render/scenario_grid.hpp"

using namespace tandem;
using render::GridCell;
using render::GridFactor;

TEST_CASE("scenario grid: 34 cells, each fixes its own factor", "[render]") {
  const auto cells = render::scenario_grid_cells();
  REQUIRE(cells.size() == 34);
  for (const GridCell& c : cells) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      const render::GridConditions g = render::draw_grid_conditions(c, seed);
      CHECK(g.light_elevation_deg >= 10);
      CHECK(g.light_elevation_deg <= 90);
      CHECK(g.distance_m >= 0.5);
      CHECK(g.distance_m <= 3.0);
      if (c.factor == GridFactor::ColourTemperature) CHECK(g.colour_temperature_k == c.level);
      if (c.factor == GridFactor::MotionBlurPx) CHECK(g.motion_blur_px == c.level);
      if (c.factor == GridFactor::Occlusion) CHECK(g.occluded == (c.level != 0));
    }
  }
}

TEST_CASE("scenario grid: light colour from the colour temperature", "[render]") {
  const Eigen::Vector3d ref = render::light_colour(5000);
  CHECK(ref.x() == Approx(1.0));
  CHECK(ref.z() == Approx(1.0));
  const Eigen::Vector3d warm = render::light_colour(3000), cold = render::light_colour(6500);
  CHECK(warm.x() == Approx(1.42).epsilon(0.02));
  CHECK(warm.z() == Approx(0.54).epsilon(0.02));
  CHECK(cold.x() == Approx(0.89).epsilon(0.02));
  CHECK(cold.z() == Approx(1.23).epsilon(0.02));
}

TEST_CASE("scenario grid: blur length and the rotor guard in front of one ball", "[render]") {
  render::Renderer r;
  std::vector<uint8_t> frame(640 * 480);
  for (int ball = 0; ball < 3; ++ball) {
    render::GridConditions g;
    g.distance_m = 1.5;
    g.motion_blur_px = 6;
    g.occluded = true;
    g.occluded_ball = ball;
    g.occluded_fraction = 0.25;
    const render::Scene s = render::grid_scene(g, 42 + uint64_t(ball), true);
    const render::GroundTruth t = r.render(s, frame.data(), frame.size());
    CHECK(t.motion_blur_px == Approx(6.0).epsilon(0.25));
    for (int i = 0; i < 3; ++i) {
      const double seen = t.balls[size_t(i)].unoccluded_fraction;
      INFO("ball " << i << " occluded ball " << ball << " seen " << seen);
      if (i == ball) {
        CHECK(seen > 0.6);
        CHECK(seen < 0.95);
      } else {
        CHECK(seen >= 0.99);
      }
    }
  }
}

TEST_CASE("scenario grid: the fill light lights the balls' shaded side", "[render]") {
  render::Renderer r;
  std::vector<uint8_t> frame(640 * 480);
  render::GridConditions g;
  g.distance_m = 1.0;
  g.light_azimuth_deg = 0;  // against the camera: the side it sees is in shade
  g.light_elevation_deg = 20;
  g.motion_blur_px = 0;
  double sum[2] = {0, 0};
  for (int fill = 0; fill < 2; ++fill) {
    g.fill_light = fill != 0;
    const render::Scene s = render::grid_scene(g, 7, true);
    const render::GroundTruth t = r.render(s, frame.data(), frame.size());
    const auto c = t.balls[0].exposure_centroid_px;
    // The red pixels (RGGB) of a 5x5 block at the ball's centre.
    for (int y = int(c.y()) - 4; y <= int(c.y()) + 4; ++y)
      for (int x = int(c.x()) - 4; x <= int(c.x()) + 4; ++x)
        if ((x & 1) == 0 && (y & 1) == 0) sum[fill] += frame[size_t(y) * 640 + size_t(x)];
  }
  CHECK(sum[1] > 1.3 * sum[0]);
}
