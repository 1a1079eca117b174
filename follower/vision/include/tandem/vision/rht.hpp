// Randomized Hough Transform circle test for one small region (Xu, Oja & Kultanen 1990;
// vision.md section 4): circles through random boundary triples vote into a dynamic
// accumulator; the best cell is then verified against every boundary point.
// Units are whatever the points are in (the detector uses pixels).
#pragma once

#include <stdint.h>

namespace tandem::vision {

struct EdgePoint {
  float x, y;
};

struct RhtConfig {
  int samples = 40;                   // K: random triples drawn
  double min_vote_fraction = 0.3;     // best accumulator cell needs >= this * K votes
  double min_inlier_fraction = 0.75;  // and this fraction of the points on its circle
  double radius_min = 0.5;            // candidate radius range, times the bbox half-size r0
  double radius_max = 1.5;
  double centre_tolerance = 0.5;   // candidate centre within this * r0 of the bbox centre
  double vote_tolerance = 0.10;    // accumulator merge tolerance on a, b, r: this * r0 ...
  double inlier_tolerance = 0.08;  // inlier band | |p - c| - r | <= this * r ...
  double min_tolerance = 1.0;      // ... but never below this (px: edge noise, lattice)
  // Triples whose points are closer than this * r0 to each other give unstable circles:
  // they are redrawn (at most 4 K draws in all).
  double min_spread = 0.5;
};

struct RhtResult {
  bool round = false;
  float cx = 0, cy = 0, r = 0;  // best circle
  float vote_fraction = 0;      // votes of the best cell / K
  float inlier_fraction = 0;    // boundary points on the best circle / all
};

// `c0x, c0y, r0`: bounding-box centre and half-size. `seed` makes the draw deterministic
// (the detector derives it from the region, so the result does not depend on scan order).
RhtResult rht_circle_test(const EdgePoint* points, int count, float c0x, float c0y, float r0,
                          uint32_t seed, const RhtConfig& config);

// Maps the points so that their second moments become isotropic (an ellipse becomes a
// circle of the same area), in place, about their mean; returns the mean and the axis
// ratio (>= 1) it undid. The detector tests roundness after this, so that a ball drawn
// out by motion blur still passes while squares and triangles do not.
float normalize_moments(EdgePoint* points, int count, float* mean_x, float* mean_y);

}  // namespace tandem::vision
