#include "tandem/vision/pattern_scale.hpp"

#include <cmath>

namespace tandem::vision {

// With a = (b − a)/baseline and m = offset/offset_radii in px per radius, x = 1/s²:
// (1 − |a|²x)(1 − |m|²x) = (a·m)²x², i.e. |a × m|² x² − (|a|² + |m|²) x + 1 = 0. Its
// smaller root is the one with |Πŷ|, |Πx̂| <= 1 (the polynomial is 1 at 0 and <= 0 at
// 1/max(|a|², |m|²)).
float implied_ball_radius_px(ImagePoint outer_a, ImagePoint outer_b, ImagePoint middle,
                             const PatternShape& shape) {
  const double base = shape.baseline_radii, off = shape.offset_radii;
  const double ax = (outer_b.x_px - outer_a.x_px) / base, ay = (outer_b.y_px - outer_a.y_px) / base;
  const double mx = (middle.x_px - 0.5 * (outer_a.x_px + outer_b.x_px)) / off;
  const double my = (middle.y_px - 0.5 * (outer_a.y_px + outer_b.y_px)) / off;
  const double aa = ax * ax + ay * ay, mm = mx * mx + my * my;
  if (aa <= 0) return 0.0f;
  const double cross = ax * my - ay * mx;
  const double q = cross * cross, lin = aa + mm;
  // The smaller root as 2c / (b + sqrt(b² − 4ac)): no cancellation, and 1 / lin when
  // a and m are parallel (q = 0: the equation is linear).
  const double x = 2.0 / (lin + std::sqrt(std::fmax(0.0, lin * lin - 4.0 * q)));
  return float(1.0 / std::sqrt(x));
}

}  // namespace tandem::vision
