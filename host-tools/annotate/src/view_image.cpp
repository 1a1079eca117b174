#include "tandem/annotate/view_image.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tandem/imageio/convert.hpp"
#include "tandem/imageio/image_files.hpp"

namespace tandem::annotate {

WhiteBalance parse_white_balance(const std::string& text) {
  WhiteBalance wb;
  if (text.empty() || text == "grey-world" || text == "gray-world") return wb;
  wb.grey_world = false;
  if (text == "raw") {
    wb.raw = true;
    return wb;
  }
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  if (!(in >> wb.gain[0] >> c1 >> wb.gain[1] >> c2 >> wb.gain[2]) || c1 != ',' || c2 != ',' ||
      !in.eof() || !(wb.gain[0] > 0 && wb.gain[1] > 0 && wb.gain[2] > 0)) {
    throw std::invalid_argument(
        "--white-balance: expected grey-world, raw or R,G,B gains > 0, got '" + text + "'");
  }
  return wb;
}

int upright_quarter_turns(const geometry::CameraMount& mount) {
  const Eigen::Vector3d up =
      mount.body_from_camera.linear().transpose() * Eigen::Vector3d(0, 0, -1);
  // Image directions after k counter-clockwise quarter turns: (x, y) -> (y, -x) per turn.
  double dx = up.x(), dy = up.y();
  int best = 0;
  double best_y = 1e9;
  for (int k = 0; k < 4; ++k) {
    if (dy < best_y) {
      best_y = dy;
      best = k;
    }
    const double nx = dy, ny = -dx;
    dx = nx;
    dy = ny;
  }
  return best;
}

void ViewImage::to_view(double x, double y, double* vx, double* vy) const {
  const double w1 = src_width - 1, h1 = src_height - 1;
  double u = x, v = y;
  switch (quarter_turns & 3) {
    case 1:
      u = y;
      v = w1 - x;
      break;
    case 2:
      u = w1 - x;
      v = h1 - y;
      break;
    case 3:
      u = h1 - y;
      v = x;
      break;
    default:
      break;
  }
  *vx = (u + 0.5) * scale - 0.5;
  *vy = (v + 0.5) * scale - 0.5;
}

ViewImage make_view(const vision::ImageView& f, const WhiteBalance& wb, int turns, int scale) {
  const int w = f.width, h = f.height;
  std::vector<uint8_t> rgb;
  if (vision::is_bayer(f.format)) {
    std::vector<uint8_t> packed(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
      std::copy(f.data + size_t(y) * size_t(f.stride), f.data + size_t(y) * size_t(f.stride) + w,
                packed.begin() + std::ptrdiff_t(size_t(y) * size_t(w)));
    rgb = imageio::demosaic(packed.data(), w, h, f.format);
  } else {
    rgb = imageio::yuyv_to_rgb(f.data, w, h);
  }
  ViewImage v;
  v.src_width = w;
  v.src_height = h;
  v.quarter_turns = turns & 3;
  v.scale = std::max(1, scale);
  if (wb.grey_world) {
    // Channel means over pixels that are not clipped (a clipped highlight has no colour).
    double sum[3] = {0, 0, 0};
    long n = 0;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3) {
      if (std::max({rgb[i], rgb[i + 1], rgb[i + 2]}) >= 250) continue;
      for (int c = 0; c < 3; ++c)
        sum[c] += rgb[i + size_t(c)];
      ++n;
    }
    for (int c = 0; c < 3; ++c)
      v.gain[c] = n > 0 && sum[c] > 0 ? sum[1] / sum[c] : 1.0;
  } else if (!wb.raw) {
    for (int c = 0; c < 3; ++c)
      v.gain[c] = wb.gain[c];
  }
  // Balanced, then a 2.2 gamma (the raw values are linear), one table per channel.
  uint8_t lut[3][256];
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < 256; ++i) {
      const double lin = std::min(1.0, i * v.gain[c] / 255.0);
      lut[c][i] = wb.raw ? uint8_t(i) : uint8_t(std::lround(255.0 * std::pow(lin, 1.0 / 2.2)));
    }
  }
  const bool swap = (v.quarter_turns & 1) != 0;
  const int rw = swap ? h : w, rh = swap ? w : h;
  v.width = rw * v.scale;
  v.height = rh * v.scale;
  v.rgb.assign(size_t(v.width) * size_t(v.height) * 3, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double fx, fy;
      const int s = v.scale;
      v.to_view(x, y, &fx, &fy);
      const int ox = int(std::lround(fx - 0.5 * (s - 1))),
                oy = int(std::lround(fy - 0.5 * (s - 1)));
      const uint8_t* p = &rgb[(size_t(y) * size_t(w) + size_t(x)) * 3];
      for (int dy = 0; dy < s; ++dy) {
        uint8_t* o = &v.rgb[(size_t(oy + dy) * size_t(v.width) + size_t(ox)) * 3];
        for (int dx = 0; dx < s; ++dx, o += 3) {
          o[0] = lut[0][p[0]];
          o[1] = lut[1][p[1]];
          o[2] = lut[2][p[2]];
        }
      }
    }
  }
  return v;
}

void write_view_png(const std::string& path, const ViewImage& view) {
  imageio::write_png(path, view.rgb.data(), view.width, view.height, 3);
}

}  // namespace tandem::annotate
