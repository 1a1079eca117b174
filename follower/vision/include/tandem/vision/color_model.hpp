// The marker colour as a box in HSV computed from camera RGB (8-bit raw values, no white
// balance): the same definition OpenCV's BGR2HSV uses, so the benchmark baseline's
// inRange thresholds are this model. Hue and saturation do not change when a surface is
// shaded, so one box covers the lit and the dark side of a ball.
#pragma once

namespace tandem::vision {

struct ColorModel {
  // Hue of the orange balls in raw camera RGB is about 32 deg (reference renderer and its
  // sensor gains), +-3 deg with the light's tint; the renderer's red and pink distractors
  // sit at 3-15 deg, yellows, browns and skin at 50-70 deg.
  double hue_min_deg = 22.0;
  double hue_max_deg = 45.0;     // may be below hue_min_deg for a box that wraps through 0
  double min_saturation = 0.55;  // (max - min) / max
  double min_value = 14.0;       // max channel, DN (8-bit): rejects dark noise
  double max_value = 255.0;
  // The looser box a region grows through once a probe inside the box above seeded it
  // (ColorLut::kGrow): the hue widened by this margin on both sides, lower saturation
  // and value, so noise on a ball's shaded side does not cut it into fragments (+6
  // points on the scenario grid's tuning frames, docs/vision.md §3.6). 0 margin and the
  // box's own limits: no hysteresis.
  double grow_hue_margin_deg = 6.0;
  double grow_min_saturation = 0.40;
  double grow_min_value = 8.0;

  bool contains(double r, double g, double b) const;
  bool grows(double r, double g, double b) const;  // in the grow box (contains() implies it)
};

// HSV of camera RGB (8-bit): hue in [0, 360) degrees, saturation 0..1, value 0..255.
void rgb_to_hsv(double r, double g, double b, double* hue_deg, double* saturation, double* value);

}  // namespace tandem::vision
