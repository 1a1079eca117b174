#include "render_outputs.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tandem/annotate/view_image.hpp"
#include "tandem/imageio/convert.hpp"
#include "tandem/imageio/image_files.hpp"
#include "truth_labels.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

void write_frame_file(const std::string& path, const std::vector<uint8_t>& frame, int w, int h,
                      vision::PixelFormat fmt, uint64_t seed) {
  const bool png = ends_with(path, ".png") || ends_with(path, ".PNG");
  try {
    if (png) {
      if (!vision::is_bayer(fmt)) {
        throw Failure(path + ": a YUYV frame cannot be a .png; use .yuyv (or --png for a view)",
                      Exit::Usage);
      }
      // A grey PNG of the mosaic: load_frame reads it back as raw Bayer (phase via --bayer).
      imageio::write_png(path, frame.data(), w, h, 1);
    } else if (vision::is_bayer(fmt)) {
      imageio::write_pgm(path, frame.data(), w, h,
                         {std::string("tandem render bayer=") + vision::to_string(fmt) +
                          " seed=" + std::to_string(seed)});
    } else {
      imageio::write_raw(path, frame.data(), frame.size());
    }
  } catch (const imageio::ImageError& e) {
    throw Failure(e.what());
  }
}

void write_view_file(const std::string& path, const std::vector<uint8_t>& frame, int w, int h,
                     vision::PixelFormat fmt, const geometry::CameraMount& mount, bool raw_view) {
  try {
    if (raw_view) {
      const std::vector<uint8_t> rgb = vision::is_bayer(fmt)
                                           ? imageio::demosaic(frame.data(), w, h, fmt)
                                           : imageio::yuyv_to_rgb(frame.data(), w, h);
      imageio::write_png(path, rgb.data(), w, h, 3);
      return;
    }
    const vision::ImageView view{frame.data(), w, h, w * vision::bytes_per_pixel(fmt), fmt};
    const annotate::ViewImage v = annotate::make_view(view, annotate::WhiteBalance{},
                                                      annotate::upright_quarter_turns(mount), 1);
    annotate::write_view_png(path, v);
  } catch (const imageio::ImageError& e) {
    throw Failure(e.what());
  }
}

void write_truth_file(const std::string& path, const render::GroundTruth& truth) {
  std::ofstream tj(path);
  if (!(tj << render::to_json(truth).dump(2) << "\n")) throw Failure(path + ": cannot write");
}

namespace {
// The named motions of --sequence, sampled every 1 / rate_hz s.
std::vector<TrajectoryPoint> named_motion(const std::string& src, double rate_hz) {
  std::vector<TrajectoryPoint> out;
  const double dt = 1.0 / rate_hz;
  const double dur = src == "hover" ? 2.0 : src == "approach" ? 3.0 : 4.0;
  for (int i = 0; i * dt < dur - 1e-9; ++i) {
    const double t = i * dt;
    TrajectoryPoint p{t, 1.6, 0, 0, 0};
    if (src == "hover") {
      p.x_m = 1.6 + 0.03 * std::sin(2 * M_PI * 0.4 * t);
      p.y_m = 0.05 * std::sin(2 * M_PI * 0.3 * t + 1.0);
      p.z_m = 0.04 * std::sin(2 * M_PI * 0.5 * t + 2.0);
      p.yaw_deg = 2.0 * std::sin(2 * M_PI * 0.25 * t);
    } else if (src == "approach") {
      p.x_m = 2.5 - 1.5 * t / dur;
    } else {
      p.y_m = 0.3 * std::sin(2 * M_PI * t / dur);
    }
    out.push_back(p);
  }
  return out;
}

// The columns of t_s, x_m, y_m, z_m, yaw_deg in the CSV header line (exit 2 if one is missing).
std::array<int, 5> trajectory_columns(const std::string& src, const std::string& line) {
  std::vector<std::string> head;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ','))
    head.push_back(c.substr(0, c.find_last_not_of(" \r") + 1));
  const char* need[5] = {"t_s", "x_m", "y_m", "z_m", "yaw_deg"};
  std::array<int, 5> col;
  for (int k = 0; k < 5; ++k) {
    col[size_t(k)] = -1;
    for (size_t i = 0; i < head.size(); ++i)
      if (head[i] == need[k]) col[size_t(k)] = int(i);
    if (col[size_t(k)] < 0)
      throw Failure(src + ": the header needs a column " + need[k], Exit::Usage);
  }
  return col;
}

// One data row (line number `row`) at the header's columns (exit 2 naming the row).
TrajectoryPoint trajectory_row(const std::string& src, int row, const std::string& line,
                               const std::array<int, 5>& col) {
  std::vector<double> v;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) {
    try {
      v.push_back(std::stod(c));
    } catch (const std::exception&) {
      throw Failure(src + ":" + std::to_string(row) + ": not a number: '" + c + "'", Exit::Usage);
    }
  }
  double f[5];
  for (int k = 0; k < 5; ++k) {
    if (col[size_t(k)] >= int(v.size())) {
      throw Failure(src + ":" + std::to_string(row) + ": too few columns", Exit::Usage);
    }
    f[k] = v[size_t(col[size_t(k)])];
  }
  return {f[0], f[1], f[2], f[3], f[4]};
}
}  // namespace

std::vector<TrajectoryPoint> load_trajectory(const std::string& src, double rate_hz) {
  if (src == "hover" || src == "approach" || src == "sideways") return named_motion(src, rate_hz);
  std::ifstream in(src);
  if (!in) {
    throw Failure("--sequence: '" + src +
                      "' is neither a readable CSV nor a motion (hover, approach, sideways)",
                  Exit::Usage);
  }
  std::string line;
  std::getline(in, line);
  const std::array<int, 5> col = trajectory_columns(src, line);
  std::vector<TrajectoryPoint> out;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty() || line == "\r") continue;
    out.push_back(trajectory_row(src, row, line, col));
  }
  if (out.empty()) throw Failure(src + ": no trajectory rows", Exit::Usage);
  return out;
}

std::vector<std::string> sequence_paths(const std::string& dir, const std::string& ext, int n,
                                        bool overwrite) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) {
    throw Failure("--out: cannot create directory '" + dir + "'", Exit::Usage);
  }
  std::vector<std::string> paths;
  for (int i = 0; i < n; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/f%04d", i);
    paths.push_back(dir + name + ext);
    const std::string truth = json_beside(paths.back());
    if (!overwrite && std::filesystem::exists(truth)) {
      throw Failure(truth +
                        ": already exists (another render's truth); use another --out "
                        "directory or --overwrite",
                    Exit::Usage);
    }
  }
  return paths;
}

}  // namespace tandem::cli
