// Frames for the vision unit tests: the built-in colour model's LUT, one scenario-grid
// cell's scene for a seed, and that scene rendered as a raw frame with its ground truth
// (shared by pattern_test.cpp and member_gap_test.cpp).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <vector>

#include "tandem/render/renderer.hpp"
#include "tandem/render/scenario_grid.hpp"
#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/color_model.hpp"

namespace tandem::vision_testing {

inline vision::ColorLut model_lut() {
  return vision::ColorLut::from_model(vision::ColorModel{});
}

// Cell `cell` of render::scenario_grid_cells() at `seed`, with or without the pattern.
inline render::Scene grid_case(int cell, uint64_t seed, bool pattern) {
  const auto cells = render::scenario_grid_cells();
  return render::grid_scene(render::draw_grid_conditions(cells[size_t(cell)], seed), seed, pattern);
}

struct Frame {
  std::vector<uint8_t> pixels = std::vector<uint8_t>(640 * 480);
  render::GroundTruth truth;
  vision::ImageView view;
};

inline void render_frame(const render::Scene& s, render::Renderer* r, Frame* f) {
  f->truth = r->render(s, f->pixels.data(), f->pixels.size());
  f->view = {f->pixels.data(), 640, 480, 640, s.sensor.format};
}

}  // namespace tandem::vision_testing
