// bench_render: the renderer alone on scenario-grid frames (one thread, one Renderer),
// for speed changes that must not change an image. Prints ms per frame and a checksum
// (FNV-1a over every frame's bytes and its truth JSON): the same checksum = the same frames.
//   bench_render [--frames N] (per cell, with and without the pattern; default 10)
//                [--seed-base S] (default 22000000000)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "tandem/render/ground_truth.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenario_grid.hpp"

using namespace tandem;

namespace {

void fnv1a(const void* data, size_t n, uint64_t* h) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < n; ++i)
    *h = (*h ^ p[i]) * 0x100000001B3ull;
}

// The seeds bench_vision_grid gives frame i of cell c (grid_run.hpp's grid_seed).
uint64_t seed_of(uint64_t base, size_t cell, int i, bool pattern) {
  return base + 1000000ull * cell + (pattern ? 0u : 500000u) + uint64_t(i);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 10;
  uint64_t seed_base = 22000000000ull;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--seed-base")) seed_base = std::strtoull(argv[i + 1], nullptr, 10);
  }
  const auto cells = render::scenario_grid_cells();
  render::Renderer r;
  std::vector<uint8_t> frame(640 * 480);
  uint64_t h = 0xCBF29CE484222325ull;
  double render_s = 0;
  long n = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    for (int k = 0; k < 2 * frames; ++k) {
      const uint64_t seed = seed_of(seed_base, c, k % frames, k < frames);
      const render::Scene s =
          render::grid_scene(render::draw_grid_conditions(cells[c], seed), seed, k < frames);
      const auto t0 = std::chrono::steady_clock::now();
      const render::GroundTruth t = r.render(s, frame.data(), frame.size());
      render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string j = render::to_json(t).dump(1);
      fnv1a(frame.data(), frame.size(), &h);
      fnv1a(j.data(), j.size(), &h);
      ++n;
    }
  }
  std::printf("%ld frames, %.2f ms per frame (render only, 1 thread), checksum %016llx\n", n,
              1e3 * render_s / double(n), static_cast<unsigned long long>(h));
  return 0;
}
