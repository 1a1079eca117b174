// Scoring detections against the renderer's ground truth (shared by the accuracy tests
// and bench_vision).
#pragma once

#include <algorithm>
#include <cmath>

#include "tandem/render/ground_truth.hpp"
#include "tandem/vision/detection.hpp"

namespace tandem::vision_scoring {

struct FrameScore {
  bool claimed = false;   // status ok or ambiguous: the detector says "here is the marker"
  bool detected = false;  // claimed, and the three markers are the three balls
  // Per marker (when detected): error of the sub-pixel and bounding-box centres against the
  // exposure-averaged silhouette centroid, and of the sub-pixel centre against the
  // projected sphere centre (what P3P wants).
  double sub_px[3] = {0, 0, 0}, bbox_px[3] = {0, 0, 0}, sub_vs_centre_px[3] = {0, 0, 0};
  double sub_dx[3] = {0, 0, 0}, sub_dy[3] = {0, 0, 0};
};

// `min_unoccluded`: a ball counts as a target when at least this fraction of it is seen
// (0.99: the ground truth's `visible`; the scenario grid's occlusion cells use 0.5).
inline FrameScore score(const vision::Detection& d, const render::GroundTruth& t,
                        double min_unoccluded = 0.99) {
  FrameScore s;
  s.claimed = d.count == 3 && (d.status == vision::DetectionStatus::Ok ||
                               d.status == vision::DetectionStatus::Ambiguous);
  if (!s.claimed || !t.pattern_present) return s;
  bool used[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    const auto& m = d.markers[size_t(i)];
    int best = -1;
    double bd = 1e9;
    for (int j = 0; j < 3; ++j) {
      const auto& c = t.balls[size_t(j)].exposure_centroid_px;
      const double e = std::hypot(m.x_px - c.x(), m.y_px - c.y());
      if (!used[j] && e < bd) {
        bd = e;
        best = j;
      }
    }
    const auto& b = t.balls[size_t(best)];
    const bool target = min_unoccluded >= 0.99 ? b.visible
                                               : t.pattern_present && b.in_image &&
                                                     b.unoccluded_fraction >= min_unoccluded;
    if (!target || bd > std::max(2.0, 0.35 * b.radius_px)) return s;
    used[best] = true;
    s.sub_px[i] = bd;
    s.sub_dx[i] = m.x_px - b.exposure_centroid_px.x();
    s.sub_dy[i] = m.y_px - b.exposure_centroid_px.y();
    s.bbox_px[i] = std::hypot(m.bbox_x_px - b.exposure_centroid_px.x(),
                              m.bbox_y_px - b.exposure_centroid_px.y());
    s.sub_vs_centre_px[i] = std::hypot(m.x_px - b.centre_px.x(), m.y_px - b.centre_px.y());
  }
  s.detected = true;
  return s;
}

// Running RMS / max.
struct ErrorStats {
  double sum2 = 0, max = 0;
  long n = 0;
  void add(double e) {
    sum2 += e * e;
    max = std::max(max, e);
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum2 / double(n)) : 0.0; }
};

}  // namespace tandem::vision_scoring
