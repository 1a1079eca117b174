#include "tandem/imageio/convert.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/vision/yuv.hpp"

namespace tandem::imageio {

using vision::PixelFormat;

namespace {
uint8_t to8(double v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}
}  // namespace

std::vector<uint8_t> demosaic(const uint8_t* bayer, int w, int h, PixelFormat phase) {
  // Bilinear: each missing channel is the mean of the 3x3 neighbours that carry it.
  std::vector<uint8_t> rgb(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int sum[3] = {0, 0, 0}, n[3] = {0, 0, 0};
      for (int dy = -1; dy <= 1; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= h) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx;
          if (xx < 0 || xx >= w) continue;
          const int c = vision::bayer_channel(phase, xx, yy);
          sum[c] += bayer[size_t(yy) * size_t(w) + size_t(xx)];
          ++n[c];
        }
      }
      uint8_t* o = &rgb[(size_t(y) * size_t(w) + size_t(x)) * 3];
      const int own = vision::bayer_channel(phase, x, y);
      for (int c = 0; c < 3; ++c) {
        o[c] = c == own ? bayer[size_t(y) * size_t(w) + size_t(x)]
                        : static_cast<uint8_t>((sum[c] + n[c] / 2) / std::max(1, n[c]));
      }
    }
  }
  return rgb;
}

std::vector<uint8_t> yuyv_to_rgb(const uint8_t* yuyv, int w, int h) {
  std::vector<uint8_t> rgb(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; x += 2) {
      const uint8_t* p = yuyv + (size_t(y) * size_t(w) + size_t(x)) * 2;
      for (int k = 0; k < 2; ++k) {
        const vision::Rgb c = vision::yuv_to_rgb({double(p[2 * k]), double(p[1]), double(p[3])});
        uint8_t* o = &rgb[(size_t(y) * size_t(w) + size_t(x + k)) * 3];
        o[0] = to8(c.r);
        o[1] = to8(c.g);
        o[2] = to8(c.b);
      }
    }
  }
  return rgb;
}

std::vector<uint8_t> mosaic(const uint8_t* rgb, int w, int h, PixelFormat phase) {
  std::vector<uint8_t> out(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      out[i] = rgb[i * 3 + size_t(vision::bayer_channel(phase, x, y))];
    }
  }
  return out;
}

std::vector<uint8_t> rgb_to_yuyv(const uint8_t* rgb, int w, int h) {
  std::vector<uint8_t> out(size_t(w) * size_t(h) * 2);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; x += 2) {
      const uint8_t* a = rgb + (size_t(y) * size_t(w) + size_t(x)) * 3;
      const uint8_t* b = a + 3;
      const vision::Yuv ya = vision::rgb_to_yuv({double(a[0]), double(a[1]), double(a[2])});
      const vision::Yuv yb = vision::rgb_to_yuv({double(b[0]), double(b[1]), double(b[2])});
      uint8_t* o = &out[(size_t(y) * size_t(w) + size_t(x)) * 2];
      o[0] = to8(ya.y);
      o[1] = to8(0.5 * (ya.u + yb.u));
      o[2] = to8(yb.y);
      o[3] = to8(0.5 * (ya.v + yb.v));
    }
  }
  return out;
}

}  // namespace tandem::imageio
