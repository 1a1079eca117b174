#include "tandem/follower/detector_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tandem/vision/pattern_scale.hpp"

namespace tandem::follower {

namespace {

// Shapes this close to the paper's are the paper's (its metres are not exact in binary).
constexpr double kSameShapeRadii = 1e-6;
// The middle ball off the outer balls' perpendicular bisector along x, or too close to
// their midpoint for its depth offset to tell it: the detector's triangle tests assume both.
constexpr double kMaxSideways_m = 0.001, kMinOffset_m = 0.01;

void check_shape(const geometry::MarkerPattern& p, const Eigen::Vector3d& offset_m) {
  if (!(p.ball_radius_m > 0) || (p.right - p.left).norm() <= 2.0 * p.ball_radius_m)
    throw std::invalid_argument("marker pattern: the outer balls must lie apart (ball radius > 0)");
  const double sideways_m = std::hypot(offset_m.y(), offset_m.z());
  if (sideways_m > kMaxSideways_m || std::abs(offset_m.x()) < kMinOffset_m) {
    throw std::invalid_argument(
        "marker pattern: the detector needs the middle ball on the pattern's x axis, at "
        "least 1 cm from the outer balls' midpoint (it is " +
        std::to_string(offset_m.x()) + " m along x, " + std::to_string(sideways_m) + " m off it)");
  }
}

}  // namespace

vision::DetectorConfig detector_config_for(const camera::CameraModel& camera,
                                           const geometry::MarkerPattern& pattern,
                                           vision::DetectorConfig base) {
  const camera::Intrinsics& k = camera.intrinsics();
  base.focal_length_px = 0.5 * (k.fx + k.fy);  // the middle ball's expected radius
  const Eigen::Vector3d offset_m = pattern.middle - 0.5 * (pattern.left + pattern.right);
  check_shape(pattern, offset_m);
  // x is towards the follower (pattern frame: x back): a positive offset is nearer.
  const double baseline = (pattern.right - pattern.left).norm() / pattern.ball_radius_m;
  const double offset = offset_m.x() / pattern.ball_radius_m;
  const vision::PatternShape paper;  // the triangle `base`'s limits are set for
  if (std::abs(baseline - paper.baseline_radii) < kSameShapeRadii &&
      std::abs(offset - paper.offset_radii) < kSameShapeRadii) {
    return base;
  }
  const double spread = baseline / paper.baseline_radii;
  base.pattern.baseline_radii = baseline;
  base.pattern.offset_radii = offset;
  base.max_spread_radii *= spread;
  base.min_spread_radii *= spread;
  base.max_middle_offset *=
      (std::abs(offset) / baseline) / (paper.offset_radii / paper.baseline_radii);
  return base;
}

}  // namespace tandem::follower
