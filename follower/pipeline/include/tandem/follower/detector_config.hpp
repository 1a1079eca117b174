// The detector's pattern tests for the follower's own camera and marker: its focal length
// and its triangle in ball radii (docs/vision.md §1.7). DetectorConfig's limits are set for
// the paper's 40 mm balls in a 22 cm x 10 cm triangle; a marker of other balls or another
// triangle scales them, so the detector that `tandem detect`, `tandem calibrate-color` and
// the follower run is the one that fits the pattern the pose step is given.
#pragma once

#include "tandem/camera/camera_model.hpp"
#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/vision/detector.hpp"

namespace tandem::follower {

// `base` with focal_length_px from the camera and, from the pattern, pattern (the outer
// balls' distance and the middle ball's offset towards the follower, in ball radii), the
// triangle's spread limits scaled by its baseline and max_middle_offset by its offset to
// baseline ratio; `base`'s limits are taken to be the paper triangle's. The paper's own
// pattern leaves them exactly as they are. Throws std::invalid_argument for a marker the
// detector's tests do not model: the middle ball must sit on the outer balls' midpoint
// line along the pattern's x axis (nearer or farther), at least 1 cm from it.
vision::DetectorConfig detector_config_for(const camera::CameraModel& camera,
                                           const geometry::MarkerPattern& pattern,
                                           vision::DetectorConfig base = {});

}  // namespace tandem::follower
