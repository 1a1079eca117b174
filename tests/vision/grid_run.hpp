// One cell of the scenario grid (render/scenario_grid.hpp): render its frames with and
// without the pattern, run the detector with the built-in colour model, count. Shared by
// the fixed-seed sample in make test (grid_test.cpp) and bench_vision_grid.
#pragma once

#include <stdint.h>

#include <cstdio>
#include <string>
#include <vector>

#include "scoring.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenario_grid.hpp"
#include "tandem/vision/detector.hpp"

namespace tandem::vision_scoring {

struct CellResult {
  int frames = 0, detected = 0, ambiguous = 0;   // pattern shown
  int fp_frames = 0, false_positive = 0;         // pattern hidden
  std::vector<uint64_t> missed_seeds, fp_seeds;  // for a look (tandem render --grid-cell)
};

// Seeds: frame i of cell c is seed_base + 1 000 000 c + i with the pattern, + 500 000
// without.
inline void save_frame(const std::string& dir, uint64_t seed, const std::vector<uint8_t>& frame,
                       const render::GroundTruth& t) {
  const std::string base = dir + "/" + std::to_string(seed);
  if (FILE* f = std::fopen((base + ".pgm").c_str(), "wb")) {
    std::fprintf(f, "P5\n# tandem render bayer=%s\n%d %d\n255\n", vision::to_string(t.format),
                 t.width, t.height);
    std::fwrite(frame.data(), 1, frame.size(), f);
    std::fclose(f);
  }
  if (FILE* f = std::fopen((base + ".json").c_str(), "w")) {
    const std::string j = render::to_json(t).dump(1);
    std::fwrite(j.data(), 1, j.size(), f);
    std::fclose(f);
  }
}

inline uint64_t grid_seed(uint64_t seed_base, int cell, int i, bool pattern) {
  return seed_base + 1000000ull * uint64_t(cell) + (pattern ? 0u : 500000u) + uint64_t(i);
}

// `save_dir` non-empty: every frame is also written there as SEED.pgm (raw, the Bayer
// phase in a comment as `tandem render` writes it) and SEED.json (ground truth), for
// `tandem detect --report` or a look.
inline CellResult run_grid_cell(const render::GridCell& cell, int cell_index, int frames,
                                int fp_frames, uint64_t seed_base, vision::Detector* det,
                                render::Renderer* r, const std::string& save_dir = "") {
  CellResult out;
  std::vector<uint8_t> frame(size_t(det->width()) * size_t(det->height()));
  for (int pass = 0; pass < 2; ++pass) {
    const bool pattern = pass == 0;
    for (int i = 0; i < (pattern ? frames : fp_frames); ++i) {
      const uint64_t seed = grid_seed(seed_base, cell_index, i, pattern);
      const render::GridConditions c = render::draw_grid_conditions(cell, seed);
      const render::Scene s = render::grid_scene(c, seed, pattern);
      const render::GroundTruth t = r->render(s, frame.data(), frame.size());
      const vision::Detection& d =
          det->detect({frame.data(), det->width(), det->height(), det->width(), s.sensor.format});
      const FrameScore sc = score(d, t, 0.5);
      if (!save_dir.empty()) save_frame(save_dir, seed, frame, t);
      if (pattern) {
        ++out.frames;
        if (sc.detected) {
          ++out.detected;
          out.ambiguous += d.status == vision::DetectionStatus::Ambiguous ? 1 : 0;
        } else {
          out.missed_seeds.push_back(seed);
        }
      } else {
        ++out.fp_frames;
        if (sc.claimed) {
          ++out.false_positive;
          out.fp_seeds.push_back(seed);
        }
      }
    }
  }
  return out;
}

}  // namespace tandem::vision_scoring
