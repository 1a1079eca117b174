// A fixed-seed sample of the scenario grid (bench_vision_grid runs more frames per cell):
// the built-in colour model, no calibration, across light direction, fill light,
// exposure, light colour, sensor gain, Bayer phase, motion blur and a rotor guard in front
// of one ball. The goal (>= 99 % per cell, < 0.1 % false positives) is NOT met yet
// (docs/vision.md §3.6): this guards the level reached against regressions.
#include <catch2/catch.hpp>
#include <cstdio>

#include "grid_run.hpp"

using namespace tandem;

TEST_CASE("scenario grid sample: the built-in colour model holds its measured level", "[vision]") {
  vision::Detector det(640, 480, vision::ColorLut::from_model(vision::ColorModel{}));
  render::Renderer r;
  constexpr int kFrames = 6;
  // Measured on these seeds: 204 / 204 detected, 0 / 204 false positive (docs/vision.md
  // §3.6); 201 / 204 before the seeding from a probe's 2x2 block, the small regions' fill
  // bound and the light read from a member's partners; 196 / 204 before the partly seen
  // balls (caps, elongated partial balls, members recentred on their partners' radius),
  // 180 / 204 before the pattern-level tests, 130 / 204 and 3 / 204 before the white
  // balance, grow box, partial-ball and triangle tests. 203 required: one frame of margin.
  constexpr double kMinRate = 0.995, kMaxFalsePositive = 0.005;
  const auto cells = render::scenario_grid_cells();
  int detected = 0, frames = 0, fp = 0, fp_frames = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    const auto res =
        vision_scoring::run_grid_cell(cells[c], int(c), kFrames, kFrames, 20260000ull, &det, &r);
    std::printf("%-22s %d/%d detected, %d/%d false positive\n", cells[c].name.c_str(), res.detected,
                res.frames, res.false_positive, res.fp_frames);
    detected += res.detected;
    frames += res.frames;
    fp += res.false_positive;
    fp_frames += res.fp_frames;
  }
  std::printf("grid sample: %d/%d detected, %d/%d false positive\n", detected, frames, fp,
              fp_frames);
  CHECK(double(detected) / frames >= kMinRate);
  CHECK(double(fp) / fp_frames <= kMaxFalsePositive);
}
