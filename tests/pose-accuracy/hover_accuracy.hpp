// The follower's position estimate end to end on rendered frames: renderer -> the
// follower's FramePipeline (detector tracking the previous frame's markers ->
// PoseEstimator fed the previous pose), scored against the renderer's ground truth. The paper's
// Table I experiment: the follower hovering 1.6 m behind the leader with small relative motion, 60
// Hz. Shared by the accuracy test (a fixed-seed sample) and bench_pose_accuracy (10 000 frames).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "../vision/scoring.hpp"
#include "tandem/follower/frame_pipeline.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"

namespace tandem::pose_accuracy {

// Error of one quantity: mean (bias), standard deviation, RMSE and largest magnitude.
struct AxisStats {
  double sum = 0, sum2 = 0, max_abs = 0;
  long n = 0;
  void add(double e) {
    sum += e;
    sum2 += e * e;
    max_abs = std::max(max_abs, std::fabs(e));
    ++n;
  }
  double mean() const { return n ? sum / double(n) : 0.0; }
  double rmse() const { return n ? std::sqrt(sum2 / double(n)) : 0.0; }
  double std_dev() const {
    const double m = mean();
    return n ? std::sqrt(std::max(0.0, sum2 / double(n) - m * m)) : 0.0;
  }
};

// One centre estimate's results: the follower's position in the paper's frame (x back,
// y right, z down; the pattern frame's z negated, so the errors differ in z's sign only).
struct CentreResult {
  AxisStats paper_m[3];
  AxisStats yaw_rad;
  long ok = 0, ambiguous = 0, no_solution = 0;
  long gross = 0;               // ok frames more than 10 cm off: a wrong pose, not noise
  std::vector<double> pose_us;  // PoseEstimator::estimate per frame
};

struct HoverAccuracy {
  long frames = 0;
  long detected = 0;  // the detector found three markers
  CentreResult subpixel, bbox;
  std::vector<double> detect_us;
  // The sub-pixel centres' errors against the silhouette centroids (px), split per frame
  // into the part common to the three balls (a shift of the whole pattern: mostly a camera
  // rotation, which barely moves the follower's position) and the rest, which is what
  // P3P turns into position error.
  vision_scoring::ErrorStats centre_px, common_px, differential_px;
};

// Scores one pipeline's pose (the estimator's own status: a detection in doubt still
// counts when its pose is ok) against the truth.
inline void score_pose(const follower::FramePipelineResult& r, const render::GroundTruth& truth,
                       double pose_us, CentreResult* out) {
  const pose::PoseEstimate& est = r.estimate;
  out->pose_us.push_back(pose_us);
  switch (est.status) {
    case pose::PoseStatus::kOk:
      ++out->ok;
      break;
    case pose::PoseStatus::kAmbiguous:
      ++out->ambiguous;
      break;
    case pose::PoseStatus::kNoSolution:
      ++out->no_solution;
      break;
  }
  if (est.status != pose::PoseStatus::kOk) return;
  const Eigen::Vector3d err =
      est.pose.follower_in_paper_m - geometry::pattern_to_paper(truth.follower_in_pattern_m);
  for (int a = 0; a < 3; ++a)
    out->paper_m[a].add(err[a]);
  out->yaw_rad.add(std::remainder(est.pose.relative_yaw_rad - truth.relative_yaw_rad, 2 * M_PI));
  if (err.norm() > 0.10) ++out->gross;
}

inline void score_centres(const vision::Detection& d, const render::GroundTruth& truth,
                          HoverAccuracy* acc) {
  const vision_scoring::FrameScore sc = vision_scoring::score(d, truth);
  if (!sc.detected) return;
  const double mx = (sc.sub_dx[0] + sc.sub_dx[1] + sc.sub_dx[2]) / 3;
  const double my = (sc.sub_dy[0] + sc.sub_dy[1] + sc.sub_dy[2]) / 3;
  acc->common_px.add(std::hypot(mx, my));
  for (int k = 0; k < 3; ++k) {
    acc->centre_px.add(sc.sub_px[k]);
    acc->differential_px.add(std::hypot(sc.sub_dx[k] - mx, sc.sub_dy[k] - my));
  }
}

inline double elapsed_us(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

// `sequences` smooth 60 Hz hover sequences of `frames_each` frames, seeds seed, seed+1, ...
// Two pipelines, one per kind of ball centre, share the sub-pixel one's detection.
inline HoverAccuracy run_hover_accuracy(uint64_t seed, int sequences, int frames_each,
                                        const render::HoverOptions& options) {
  HoverAccuracy acc;
  render::Renderer renderer;
  follower::PipelineConfig config;
  config.camera = options.camera;
  config.mount = options.mount;
  config.centre = follower::CentreKind::Subpixel;
  follower::FramePipeline sub(config);
  config.centre = follower::CentreKind::BoundingBox;
  follower::FramePipeline bbox(config);
  constexpr double kRateHz = 60.0;
  std::vector<uint8_t> frame(640 * 480);
  for (int s = 0; s < sequences; ++s) {
    const render::HoverSequence seq(seed + uint64_t(s), options, kRateHz);
    sub.reset();
    bbox.reset();
    for (int i = 0; i < frames_each; ++i) {
      const render::Scene scene = seq.frame(i);
      const render::GroundTruth truth = renderer.render(scene, frame.data(), frame.size());
      const vision::ImageView view{frame.data(), 640, 480, 640, scene.sensor.format};
      const uint64_t capture_us = uint64_t(std::llround(i * 1e6 / kRateHz));
      auto t0 = std::chrono::steady_clock::now();
      const vision::Detection& d = sub.detect(view);
      acc.detect_us.push_back(elapsed_us(t0));
      ++acc.frames;
      t0 = std::chrono::steady_clock::now();
      const follower::FramePipelineResult& rs = sub.solve(d, capture_us);
      const double sub_us = elapsed_us(t0);
      t0 = std::chrono::steady_clock::now();
      const follower::FramePipelineResult& rb = bbox.solve(rs.detection, capture_us);
      const double bbox_us = elapsed_us(t0);
      if (!rs.pose_ran) continue;  // an invalid frame has no markers either
      ++acc.detected;
      score_centres(rs.detection, truth, &acc);
      score_pose(rs, truth, sub_us, &acc.subpixel);
      score_pose(rb, truth, bbox_us, &acc.bbox);
    }
  }
  return acc;
}

// The paper's Table I layout (cm): RMSE, standard deviation and maximum error per axis.
inline void print_table(const char* title, const CentreResult& r) {
  std::printf("%s: %ld ok, %ld ambiguous, %ld no solution, %ld gross (> 10 cm)\n", title, r.ok,
              r.ambiguous, r.no_solution, r.gross);
  std::printf("             x [cm]   y [cm]   z [cm]   yaw [deg]\n");
  const char* rows[] = {"RMSE", "std dev", "max error", "mean"};
  for (int row = 0; row < 4; ++row) {
    std::printf("  %-9s", rows[row]);
    auto v = [&](const AxisStats& a) {
      return row == 0 ? a.rmse() : row == 1 ? a.std_dev() : row == 2 ? a.max_abs : a.mean();
    };
    for (int a = 0; a < 3; ++a)
      std::printf("  %7.3f", 100 * v(r.paper_m[a]));
    std::printf("  %8.3f\n", v(r.yaw_rad) * 180 / M_PI);
  }
}

}  // namespace tandem::pose_accuracy
