// The centre of a circle of known radius through the outer arc of a contour that is only
// partly the circle's: a ball seen only in part (a lit cap whose shaded side is darker than
// the colour model, or one cut by a rotor guard) whose radius is known from the other
// balls of the pattern (docs/vision.md §1.7). A free circle fit needs much of the circle;
// with the radius known, two points of the arc fix the centre.
#pragma once

#include "tandem/vision/rht.hpp"

namespace tandem::vision {

struct KnownRadiusFit {
  bool found = false;
  float cx = 0, cy = 0;
  int inliers = 0;  // points within the band of the circle
  int outside = 0;  // points outside it
};

// Candidate centres from point pairs (the two circles of radius r_px through both), each
// within max_shift_px of (cx0, cy0), scored by the points on the circle (within max(1 px,
// 0.08 r)) minus twice those outside it (the region lies inside the ball's silhouette);
// the best one refined by least squares on its points. Found when at least
// min_inlier_fraction of the points are on it. Deterministic; about 100 candidates.
KnownRadiusFit known_radius_centre(const EdgePoint* pts, int n, float r_px, float cx0, float cy0,
                                   float max_shift_px, float min_inlier_fraction = 0.35f);

}  // namespace tandem::vision
