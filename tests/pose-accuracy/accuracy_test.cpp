// Position accuracy of detector + P3P on rendered frames in the paper's Table I setting
// (hovering 1.6 m behind the leader, 60 Hz, reference camera: f = 600 px, k1 = -0.36,
// read noise 0.5 DN, blur 1-2 px). The target is half the paper's errors:
// RMSE <= 0.99 / 0.74 / 0.64 cm in x / y / z. A fixed-seed sample of 600 frames;
// bench_pose_accuracy runs 10 000.
#include <catch2/catch.hpp>

#include "hover_accuracy.hpp"

using namespace tandem;
using namespace tandem::pose_accuracy;

// Under ASan/UBSan (asan preset) rendering is ~5x slower: the same checks on the first
// 40 frames of each sequence keep the run near a minute.
#ifdef TANDEM_SANITIZED
constexpr int kFramesPerSequence = 40;
#else
constexpr int kFramesPerSequence = 200;
#endif

TEST_CASE("hovering 1.6 m behind: position RMSE at most half the paper's", "[pose-accuracy]") {
  render::HoverOptions options;
  options.distance_m = 1.6;
  const HoverAccuracy acc = run_hover_accuracy(5000, 3, kFramesPerSequence, options);
  std::printf("sub-pixel centre error RMS %.3f px: common %.3f px, differential %.3f px\n",
              acc.centre_px.rms(), acc.common_px.rms(), acc.differential_px.rms());
  print_table("sub-pixel centres", acc.subpixel);
  print_table("bounding-box centres (the paper's)", acc.bbox);
  REQUIRE(acc.frames == 3 * kFramesPerSequence);
  CHECK(acc.detected * 1000 >= 995 * acc.frames);  // >= 99.5 %
  const CentreResult& r = acc.subpixel;
  CHECK(r.ok >= acc.detected - 4);
  CHECK(r.gross == 0);
  CHECK(r.paper_m[0].rmse() <= 0.0099);
  CHECK(r.paper_m[1].rmse() <= 0.0074);
  CHECK(r.paper_m[2].rmse() <= 0.0064);
  // The sub-pixel centres are what earns it: with the paper's bounding-box centres the
  // same frames give errors of the paper's order.
  for (int a = 0; a < 3; ++a)
    CHECK(r.paper_m[a].rmse() < 0.5 * acc.bbox.paper_m[a].rmse());
}
