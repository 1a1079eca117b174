// A raw frame as a person wants to see it: demosaiced (bilinear), white-balanced (grey
// world or given gains), gamma 2.2, turned by quarter turns so that up is up (the paper's
// camera is rolled 90 degrees), and scaled up by an integer factor for drawing on.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/vision/pixel_format.hpp"

namespace tandem::annotate {

struct WhiteBalance {
  bool grey_world = true;      // gains from the frame's channel means
  bool raw = false;            // no balance, no gamma: the camera's raw colours
  double gain[3] = {1, 1, 1};  // R, G, B when neither of the above
};
// "grey-world", "raw" or "R,G,B" gains; throws std::invalid_argument naming the text.
WhiteBalance parse_white_balance(const std::string& text);

struct ViewImage {
  int width = 0, height = 0;  // px of the view
  std::vector<uint8_t> rgb;   // row-major RGB
  int src_width = 0, src_height = 0, quarter_turns = 0, scale = 1;
  double gain[3] = {1, 1, 1};  // the white balance applied
  // Frame pixel coordinates (pixel centres at integers) -> view coordinates.
  void to_view(double x_px, double y_px, double* vx, double* vy) const;
};

// Counter-clockwise quarter turns that bring the body's up (FRD -z) closest to image up.
int upright_quarter_turns(const geometry::CameraMount& mount);

ViewImage make_view(const vision::ImageView& frame, const WhiteBalance& wb, int quarter_turns,
                    int scale);

// Writes the view as an 8-bit RGB PNG; throws imageio::ImageError naming the file.
void write_view_png(const std::string& path, const ViewImage& view);

}  // namespace tandem::annotate
