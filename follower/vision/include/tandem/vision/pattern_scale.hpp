// The ball radius that the image of the three-ball triangle implies (weak perspective):
// a pattern check that uses the triangle's shape and the balls' size together, so three
// round regions that fit the triangle's layout but not at their own size are rejected
// (docs/vision.md §1.7).
#pragma once

namespace tandem::vision {

struct PatternShape {
  double baseline_radii = 11.0;  // outer balls' distance / ball radius (0.22 m / 0.02 m)
  double offset_radii = 5.0;     // middle ball's offset from their midpoint / radius (0.10 m)
};

struct ImagePoint {
  float x_px = 0, y_px = 0;
};

// Under weak perspective the outer pair's image vector is s·Π·ŷ·baseline and the middle
// ball's offset from their midpoint s·Π·x̂·offset, with Π the image plane's projection of
// the orthonormal pattern axes ŷ, x̂ and s the image radius of a ball: (1 − |Πŷ|²)(1 −
// |Πx̂|²) = (Πŷ·Πx̂)² fixes s. Returns s (px), or 0 when the outer balls coincide.
float implied_ball_radius_px(ImagePoint outer_a, ImagePoint outer_b, ImagePoint middle,
                             const PatternShape& shape = {});

}  // namespace tandem::vision
