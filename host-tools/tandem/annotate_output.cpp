#include "annotate_output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "verbs.hpp"

namespace tandem::cli {

FrameAnnotator::FrameAnnotator(const std::string& dir, const std::string& white_balance,
                               const geometry::CameraMount& mount, const vision::ColorLut& lut)
    : dir_(dir), lut_(lut) {
  try {
    wb_ = annotate::parse_white_balance(white_balance);
  } catch (const std::invalid_argument& e) {
    throw Failure(e.what(), Exit::Usage);
  }
  turns_ = annotate::upright_quarter_turns(mount);
  style_ = annotate::ball_names_by_y(mount);
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    throw Failure("--annotate: cannot create directory '" + dir_ + "'", Exit::Usage);
  }
}

std::string FrameAnnotator::write(const std::string& frame_path, const imageio::Frame& frame,
                                  const vision::Detection& d,
                                  const std::vector<std::string>& text) const {
  namespace fs = std::filesystem;
  const std::string out = (fs::path(dir_) / fs::path(frame_path).stem()).string() + ".png";
  std::error_code ec;
  if (fs::exists(out) && fs::equivalent(out, frame_path, ec)) {
    throw Failure(out + ": is the input frame; choose another --annotate directory");
  }
  annotate::ViewImage v = annotate::make_view(frame.view(), wb_, turns_, 2);
  const auto regions = annotate::lut_regions(frame.view(), lut_, 2, {d.gain_r, d.gain_b});
  annotate::draw_detection(&v, d, regions, text, style_);
  try {
    annotate::write_view_png(out, v);
  } catch (const std::exception& e) {
    throw Failure(e.what());
  }
  return out;
}

std::vector<std::string> pose_text(const std::string& path, const std::string& status,
                                   const std::string& reason, bool pose_ok,
                                   const Eigen::Vector3d& p, double yaw_rad) {
  std::vector<std::string> lines{path + ": " + status};
  if (pose_ok) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "follower in pattern frame (%.3f, %.3f, %.3f) m, yaw %.2f deg",
                  p.x(), p.y(), p.z(), yaw_rad * 180.0 / M_PI);
    lines.emplace_back(buf);
  } else {
    lines.push_back(reason);
  }
  lines.emplace_back("magenta: marker-coloured regions not chosen");
  return lines;
}

}  // namespace tandem::cli
