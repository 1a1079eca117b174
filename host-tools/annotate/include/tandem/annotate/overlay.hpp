// Drawing the detector's result on a view: found markers (circle of the measured radius,
// centre cross, L/M/R label), colour regions the detector did not choose (another
// colour), and text lines (status, pose) in a box at the top.
#pragma once

#include <string>
#include <vector>

#include "tandem/annotate/view_image.hpp"
#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/detection.hpp"
#include "tandem/vision/white_balance.hpp"

namespace tandem::annotate {

// A connected region of LUT cells, px (inclusive bounding box), from lut_regions().
struct RegionBox {
  int x0_px, y0_px, x1_px, y1_px;
  int cells;
};

// Every 4-connected region of cells the colour LUT marks (as the detector's cells: 2x2
// pixels, Bayer R and B scaled by the detector's white balance `wb`, Detection::gain_r/b),
// at least `min_cells` large.
std::vector<RegionBox> lut_regions(const vision::ImageView& frame, const vision::ColorLut& lut,
                                   int min_cells = 2, const vision::WhiteBalanceGains& wb = {});

struct OverlayStyle {
  // Label of each reported marker (the detector sorts them by image y).
  std::string names[3] = {"1", "2", "3"};
};
// The ball names in ascending image y under `mount`, seen from behind the leader: for
// the paper's mount (image y = body left) R, M, L.
OverlayStyle ball_names_by_y(const geometry::CameraMount& mount);

// Draws on `view` in place. `rejected`: regions that overlap no reported marker are
// outlined in magenta. Markers in green (ok), yellow (ambiguous) or red (too_few).
void draw_detection(ViewImage* view, const vision::Detection& d,
                    const std::vector<RegionBox>& rejected, const std::vector<std::string>& text,
                    const OverlayStyle& style = {});

}  // namespace tandem::annotate
