// Ball labels beside a frame (FRAME.json: the renderer's ground truth, or any file with
// {"balls": [{"centre_px": [x, y], "radius_px": r}, ...]}), read by calibrate-color and
// by `tandem detect --report`.
#pragma once

#include <string>
#include <vector>

namespace tandem::cli {

struct LabelledBall {
  double x_px, y_px, radius_px;
  bool visible;  // "visible" (default true): fully seen, a clean colour sample
  // A ball the detector should find: visible, or (render truth) in the image with at
  // least half of it unoccluded; never when "pattern_present" is false.
  bool target;
};

// FRAME.pgm -> FRAME.json (a name without an extension gets ".json" appended).
std::string json_beside(const std::string& frame_path);
// Prefers "exposure_centroid_px", then "centre_px" ("center_px"). Throws
// std::runtime_error naming the file when it cannot be read or has no "balls" array.
std::vector<LabelledBall> read_ball_labels(const std::string& json_path);

}  // namespace tandem::cli
