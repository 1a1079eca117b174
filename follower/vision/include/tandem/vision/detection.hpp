// What the detector reports for one frame.
#pragma once

#include <stdint.h>

#include <array>

namespace tandem::vision {

enum class DetectionStatus : uint8_t {
  Ok,            // three round regions consistent with the pattern, clearly the largest
  TooFew,        // fewer than three round regions that can form the pattern (the largest
                 // round regions found, up to three, are still reported)
  Ambiguous,     // another round region could stand in for one of the three: the largest
                 // consistent triple is reported, but which three are the balls is in doubt
  InvalidFrame,  // null data, wrong size or stride for this detector
};
const char* to_string(DetectionStatus s);

struct Marker {
  float x_px = 0, y_px = 0;            // sub-pixel centre (see docs/vision.md)
  float bbox_x_px = 0, bbox_y_px = 0;  // bounding-box centre (the paper's estimate)
  float radius_px = 0;                 // from the sub-pixel edge positions
  float roundness = 0;                 // RHT: fraction of edge points on the best circle
  float votes = 0;                     // RHT: vote fraction of the best accumulator cell
  int32_t area_px = 0;                 // pixels in the region (4 per cell)
  int16_t x0_px = 0, y0_px = 0, x1_px = 0, y1_px = 0;  // bounding box, inclusive
};

struct DetectionCounters {
  uint32_t probes = 0;            // scan-grid probes
  uint32_t cells_classified = 0;  // LUT look-ups, probes included
  uint32_t regions = 0;           // connected regions grown
  uint32_t rejected_border = 0;   // touching the image border
  uint32_t rejected_size = 0;     // bbox side outside [min_bbox_px, max_bbox_px]
  uint32_t rejected_aspect = 0;
  uint32_t rejected_fill = 0;
  uint32_t rejected_contrast = 0;   // no colour contrast or too few edges to measure
  uint32_t rejected_roundness = 0;  // RHT said no
  uint32_t round_regions = 0;       // passed everything
  uint32_t ragged_regions = 0;      // passed, round only by the loose thresholds (candidates
                                    // that the triple's pattern tests must confirm)
  uint32_t region_overflow = 0;     // candidates dropped: max_regions reached
};

struct Detection {
  std::array<Marker, 3> markers{};  // the first `count`, sorted by image y (top first)
  int count = 0;
  DetectionStatus status = DetectionStatus::TooFew;
  DetectionCounters counters{};
  bool tracked = false;                // tracking windows alone found three round regions
  bool full_scan = false;              // the full-frame scan ran
  float gain_r = 1.0f, gain_b = 1.0f;  // white balance applied before the colour look-up
  bool rebalanced = false;  // the full scan ran twice: this frame's gains were not the last
};

}  // namespace tandem::vision
