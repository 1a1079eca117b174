// Writing what `tandem render` produced: the frame (.pgm, a grey .png mosaic, or raw YUYV),
// the viewable PNG (upright and white-balanced unless --raw-view), the ground truth; and
// the frame sequences of --sequence (a trajectory CSV or a named motion).
#pragma once

#include <string>
#include <vector>

#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/render/ground_truth.hpp"
#include "tandem/render/scene.hpp"

namespace tandem::cli {

// The frame file: by extension .png -> an 8-bit grey PNG of the Bayer mosaic (what
// `detect` reads back as raw), else PGM (Bayer) or raw (YUYV). A .png name for a YUYV
// frame is refused (Failure, exit 2). Throws Failure naming the file.
void write_frame_file(const std::string& path, const std::vector<uint8_t>& frame, int width,
                      int height, vision::PixelFormat format, uint64_t seed);
// The viewable PNG: `raw_view` = the demosaiced raw colours as before (no balance, no
// gamma, camera orientation); else upright under `mount`, grey-world balanced, gamma 2.2.
void write_view_file(const std::string& path, const std::vector<uint8_t>& frame, int width,
                     int height, vision::PixelFormat format, const geometry::CameraMount& mount,
                     bool raw_view);
void write_truth_file(const std::string& path, const render::GroundTruth& truth);

// One pose of a --sequence: time (s), follower body position in the pattern frame (m),
// relative yaw (deg).
struct TrajectoryPoint {
  double t_s;
  double x_m, y_m, z_m, yaw_deg;
};
// CSV with a header naming t_s,x_m,y_m,z_m,yaw_deg (any order, other columns ignored), or
// a named motion: "hover" (2 s at 1.6 m, small wobble), "approach" (2.5 m to 1.0 m in
// 3 s), "sideways" (+-0.3 m at 1.6 m, 4 s), sampled at `rate_hz`. Throws Failure (exit 2)
// naming the file or the motion.
std::vector<TrajectoryPoint> load_trajectory(const std::string& csv_or_name, double rate_hz);

// "frames/f%04d.pgm"-style: DIR + "/f" + 4-digit index + ext. Refuses (Failure, exit 2)
// when any frame's truth file already exists and `overwrite` is false.
std::vector<std::string> sequence_paths(const std::string& dir, const std::string& ext, int n,
                                        bool overwrite);

}  // namespace tandem::cli
