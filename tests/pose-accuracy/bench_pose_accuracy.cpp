// bench_pose_accuracy: the paper's Table I experiment on 10 000 rendered frames (ten
// 1000-frame hover sequences at 60 Hz, 1.6 m behind the leader, fixed seeds): the
// follower's position error per axis in the paper's frame, with the detector's sub-pixel
// centres and with the paper's bounding-box centres, next to the paper's figures.
//
//   bench_pose_accuracy [--sequences N] [--frames M] [--distance D]
#include <cstdlib>
#include <cstring>
#include <string>

#include "hover_accuracy.hpp"
#include "tandem/test/bench.hpp"

using namespace tandem;
using namespace tandem::pose_accuracy;

namespace {
double quantile(const std::vector<double>& v, double q) {
  return test::quantile(v, q, 0);
}
}  // namespace

int main(int argc, char** argv) {
  int sequences = 10, frames = 1000;
  render::HoverOptions options;
  options.distance_m = 1.6;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--sequences") && has_value) {
      sequences = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--frames") && has_value) {
      frames = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--distance") && has_value) {
      options.distance_m = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: bench_pose_accuracy [--sequences N] [--frames M] [--distance D]\n");
      return 2;
    }
  }
  if (sequences <= 0 || frames <= 0 || options.distance_m < 0.3 || options.distance_m > 5) {
    std::fprintf(stderr, "bench_pose_accuracy: need N, M > 0 and 0.3 <= D <= 5 m\n");
    return 2;
  }
  std::printf(
      "bench_pose_accuracy: %d sequences x %d frames at 60 Hz, %.2f m behind, seeds "
      "70000...\n",
      sequences, frames, options.distance_m);
  const HoverAccuracy acc = run_hover_accuracy(70000, sequences, frames, options);
  std::printf("frames %ld, detected %ld (%.3f %%)\n\n", acc.frames, acc.detected,
              100.0 * double(acc.detected) / double(acc.frames));
  std::printf(
      "sub-pixel centre error RMS %.3f px (max %.2f): common to the three balls %.3f px, "
      "differential %.3f px\n\n",
      acc.centre_px.rms(), acc.centre_px.max, acc.common_px.rms(), acc.differential_px.rms());
  print_table("sub-pixel centres", acc.subpixel);
  std::printf("\n");
  print_table("bounding-box centres (the paper's)", acc.bbox);
  const double paper[3] = {1.98, 1.48, 1.27}, target[3] = {0.99, 0.74, 0.64};
  std::printf("\nRMSE [cm]          x       y       z\n");
  std::printf("  paper          %6.2f  %6.2f  %6.2f\n", paper[0], paper[1], paper[2]);
  std::printf("  target         %6.2f  %6.2f  %6.2f\n", target[0], target[1], target[2]);
  std::printf("  sub-pixel      %6.2f  %6.2f  %6.2f\n", 100 * acc.subpixel.paper_m[0].rmse(),
              100 * acc.subpixel.paper_m[1].rmse(), 100 * acc.subpixel.paper_m[2].rmse());
  std::printf("  bounding box   %6.2f  %6.2f  %6.2f\n", 100 * acc.bbox.paper_m[0].rmse(),
              100 * acc.bbox.paper_m[1].rmse(), 100 * acc.bbox.paper_m[2].rmse());
  std::printf("  sub-pixel / paper  %.2f  %.2f  %.2f\n",
              100 * acc.subpixel.paper_m[0].rmse() / paper[0],
              100 * acc.subpixel.paper_m[1].rmse() / paper[1],
              100 * acc.subpixel.paper_m[2].rmse() / paper[2]);
  bool met = true;
  for (int a = 0; a < 3; ++a)
    met = met && 100 * acc.subpixel.paper_m[a].rmse() <= target[a];
  std::printf("target %s\n\n", met ? "met" : "NOT met");
  std::printf("time per frame (us, this machine, shared)  median    p99\n");
  std::printf("  detect (tracking)                        %7.1f  %7.1f\n",
              quantile(acc.detect_us, 0.5), quantile(acc.detect_us, 0.99));
  std::printf("  pose (sub-pixel)                         %7.1f  %7.1f\n",
              quantile(acc.subpixel.pose_us, 0.5), quantile(acc.subpixel.pose_us, 0.99));
  return met ? 0 : 1;
}
