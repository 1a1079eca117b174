#include "tandem/vision/color_model.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::vision {

void rgb_to_hsv(double r, double g, double b, double* hue_deg, double* saturation, double* value) {
  const double mx = std::max({r, g, b});
  const double mn = std::min({r, g, b});
  const double range = mx - mn;
  *value = mx;
  *saturation = mx > 0 ? range / mx : 0.0;
  double h = 0;
  if (range > 0) {
    if (mx == r) {
      h = 60.0 * (g - b) / range;
    } else if (mx == g) {
      h = 120.0 + 60.0 * (b - r) / range;
    } else {
      h = 240.0 + 60.0 * (r - g) / range;
    }
  }
  if (h < 0) h += 360.0;
  *hue_deg = h;
}

bool ColorModel::contains(double r, double g, double b) const {
  double h, s, v;
  rgb_to_hsv(r, g, b, &h, &s, &v);
  if (v < min_value || v > max_value || s < min_saturation) return false;
  if (hue_min_deg <= hue_max_deg) return h >= hue_min_deg && h <= hue_max_deg;
  return h >= hue_min_deg || h <= hue_max_deg;
}

bool ColorModel::grows(double r, double g, double b) const {
  ColorModel loose = *this;
  loose.hue_min_deg = std::fmod(hue_min_deg - grow_hue_margin_deg + 360.0, 360.0);
  loose.hue_max_deg = std::fmod(hue_max_deg + grow_hue_margin_deg, 360.0);
  loose.min_saturation = std::min(min_saturation, grow_min_saturation);
  loose.min_value = std::min(min_value, grow_min_value);
  return loose.contains(r, g, b);
}

}  // namespace tandem::vision
