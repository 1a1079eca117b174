// `--annotate DIR` of detect and pose: one PNG per frame in DIR (the frame's base name
// with .png), upright, white-balanced, with the markers, the colour regions not chosen
// and text lines (status, pose). Refuses to overwrite an input frame.
#pragma once

#include <string>
#include <vector>

#include "tandem/annotate/overlay.hpp"
#include "tandem/annotate/view_image.hpp"
#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/imageio/frame_file.hpp"
#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/detection.hpp"

namespace tandem::cli {

class FrameAnnotator {
 public:
  // Empty `dir`: disabled. Creates DIR; throws Failure (exit 2) on a bad --white-balance
  // or a DIR that cannot be created.
  FrameAnnotator(const std::string& dir, const std::string& white_balance,
                 const geometry::CameraMount& mount, const vision::ColorLut& lut);
  bool enabled() const { return !dir_.empty(); }
  // Writes DIR/<name>.png; returns its path. Throws Failure naming the file on error.
  std::string write(const std::string& frame_path, const imageio::Frame& frame,
                    const vision::Detection& d, const std::vector<std::string>& text) const;

 private:
  std::string dir_;
  annotate::WhiteBalance wb_;
  int turns_ = 0;
  annotate::OverlayStyle style_;
  vision::ColorLut lut_;
};

// The text of a pose picture: file, status (or the reason there is no pose), position
// in the pattern frame (m) and relative yaw (deg).
std::vector<std::string> pose_text(const std::string& path, const std::string& status,
                                   const std::string& reason, bool pose_ok,
                                   const Eigen::Vector3d& follower_in_pattern_m,
                                   double relative_yaw_rad);

}  // namespace tandem::cli
