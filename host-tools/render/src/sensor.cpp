// Optics and sensor: far-field motion blur, Gaussian PSF, Bayer sampling, noise, ADC.
#include <algorithm>
#include <cmath>

#include "render_internal.hpp"
#include "tandem/vision/yuv.hpp"

namespace tandem::render::detail {

void line_blur(const Eigen::Vector2d& shift, Buffers* b) {
  const double len = shift.norm();
  if (len < 0.5) return;
  const int taps = int(std::ceil(len)) + 1;
  const int w = b->w, h = b->h;
  // Output only where the PSF will read (b->psf); sources lie in b->far.
  const int x0 = b->psf[0], x1 = b->psf[2], y0 = b->psf[1], y1 = b->psf[3];
  std::vector<float> r0(size_t(w) + 2);
  for (int c = 0; c < 3; ++c) {
    const std::vector<float>& src = b->plane[size_t(c)];
    std::vector<float>& dst = b->tmp[size_t(c)];
    dst.resize(src.size());
    for (int y = y0; y <= y1; ++y)
      std::fill(&dst[size_t(y) * size_t(w) + size_t(x0)],
                &dst[size_t(y) * size_t(w) + size_t(x1)] + 1, 0.0f);
    for (int k = 0; k < taps; ++k) {
      const double f = double(k) / double(taps - 1) - 0.5;
      const double dx = shift.x() * f, dy = shift.y() * f;
      const int ix = int(std::floor(dx)), iy = int(std::floor(dy));
      const float fx = float(dx - ix), fy = float(dy - iy);
      for (int y = y0; y <= y1; ++y) {
        // The two source rows, shifted by ix and clamped at the edges.
        const float* s0 = &src[size_t(std::clamp(y + iy, 0, h - 1)) * size_t(w)];
        const float* s1 = &src[size_t(std::clamp(y + iy + 1, 0, h - 1)) * size_t(w)];
        for (int x = x0; x <= x1 + 1; ++x) {
          const int xs = std::clamp(x + ix, 0, w - 1);
          r0[size_t(x)] = (1 - fy) * s0[xs] + fy * s1[xs];
        }
        float* o = &dst[size_t(y) * size_t(w)];
        for (int x = x0; x <= x1; ++x)
          o[x] += (1 - fx) * r0[size_t(x)] + fx * r0[size_t(x + 1)];
      }
    }
    const float inv = 1.0f / float(taps);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        dst[size_t(y) * size_t(w) + size_t(x)] *= inv;
    std::swap(b->plane[size_t(c)], b->tmp[size_t(c)]);
  }
}

void gaussian_blur(double sigma, Buffers* b) {
  if (sigma < 0.05) return;
  const int rad = int(std::ceil(3.0 * sigma));
  std::vector<float> k(size_t(2 * rad + 1));
  double sum = 0;
  for (int i = -rad; i <= rad; ++i)
    sum += (k[size_t(i + rad)] = float(std::exp(-0.5 * i * i / (sigma * sigma))));
  for (float& v : k)
    v = float(v / sum);
  const int w = b->w, h = b->h;
  // Output b->region; the horizontal pass covers the rows the vertical one reads.
  const int x0 = b->region[0], x1 = b->region[2], y0 = b->region[1], y1 = b->region[3];
  const int hy0 = std::max(0, y0 - rad), hy1 = std::min(h - 1, y1 + rad);
  const int n = x1 - x0 + 1;
  std::vector<float> line(size_t(n + 2 * rad));
  for (int c = 0; c < 3; ++c) {
    std::vector<float>& p = b->plane[size_t(c)];
    std::vector<float>& t = b->tmp[size_t(c)];
    t.resize(p.size());
    // Horizontal pass into t (edges clamped); taps outer, pixels inner so it vectorises.
    for (int y = hy0; y <= hy1; ++y) {
      const float* src = &p[size_t(y) * size_t(w)];
      for (int x = x0 - rad; x <= x1 + rad; ++x)
        line[size_t(x - x0 + rad)] = src[std::clamp(x, 0, w - 1)];
      float* dst = &t[size_t(y) * size_t(w) + size_t(x0)];
      std::fill(dst, dst + n, 0.0f);
      for (int i = 0; i <= 2 * rad; ++i) {
        const float kv = k[size_t(i)];
        const float* l = &line[size_t(i)];
        for (int x = 0; x < n; ++x)
          dst[x] += kv * l[x];
      }
    }
    // Vertical pass back into p.
    for (int y = y0; y <= y1; ++y) {
      float* dst = &p[size_t(y) * size_t(w) + size_t(x0)];
      std::fill(dst, dst + n, 0.0f);
      for (int i = -rad; i <= rad; ++i) {
        const float kv = k[size_t(i + rad)];
        const float* src = &t[size_t(std::clamp(y + i, 0, h - 1)) * size_t(w) + size_t(x0)];
        for (int x = 0; x < n; ++x)
          dst[x] += kv * src[x];
      }
    }
  }
}

namespace {
// Three standard normal deviates for one pixel: a hash of the frame's key and the pixel
// index, so a pixel's noise does not depend on which other pixels are drawn.
void pixel_deviates(uint64_t key, size_t index, float* z) {
  uint64_t v = key + 0x9E3779B97F4A7C15ull * (uint64_t(index) + 1);
  v = (v ^ (v >> 30)) * 0xBF58476D1CE4E5B9ull;
  v = (v ^ (v >> 27)) * 0x94D049BB133111EBull;
  FastNormal::instance().three(v ^ (v >> 31), z);
}
}  // namespace

void expose(const Scene& s, const std::vector<float>& fpn, Rng* rng, const Buffers& b,
            uint8_t* out) {
  const Sensor& sn = s.sensor;
  const int w = b.w, h = b.h;
  const float te = float(sn.exposure_s);
  const float gain = float(sn.analog_gain / sn.electrons_per_dn10);  // DN10 per electron
  const float photon_var = sn.photon_noise ? gain * gain : 0.0f;     // DN10^2 per electron
  const float read_var = float(sn.read_noise_dn10 * sn.read_noise_dn10);
  const float dark = float(sn.dark_dn10);
  const uint64_t key = rng->next();
  auto dn8 = [&](float radiance, int x, float z) {
    const float ne = std::max(0.0f, radiance * te);
    const float mean = gain * ne + dark + fpn[size_t(x)];
    const float v = mean + std::sqrt(photon_var * ne + read_var) * z;
    const int dn10 = v <= 0.0f ? 0 : std::min(1023, int(v + 0.5f));  // ADC: round, clip
    return dn10 >> 2;
  };
  const int x0 = b.region[0], x1 = b.region[2], y0 = b.region[1], y1 = b.region[3];
  const size_t bpp = size_t(vision::bytes_per_pixel(sn.format));
  if (x0 != 0 || y0 != 0 || x1 != w - 1 || y1 != h - 1)
    std::fill(out, out + size_t(w) * size_t(h) * bpp, uint8_t(0));
  float z[3];
  if (vision::is_bayer(sn.format)) {
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        const int c = vision::bayer_channel(sn.format, x, y);
        pixel_deviates(key, i, z);
        out[i] = uint8_t(dn8(b.plane[size_t(c)][i], x, z[0]));
      }
    }
    return;
  }
  // YUYV: a webcam-style output of the same sensor, every channel at every pixel (no
  // demosaic), converted to BT.601 limited range and subsampled 4:2:2.
  // YUYV pairs: the region widened to even x.
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0 & ~1; x <= x1; x += 2) {
      vision::Yuv yuv[2];
      for (int k = 0; k < 2; ++k) {
        const size_t i = size_t(y) * size_t(w) + size_t(x + k);
        pixel_deviates(key, i, z);
        const double r = dn8(b.plane[0][i], x + k, z[0]), g = dn8(b.plane[1][i], x + k, z[1]),
                     bl = dn8(b.plane[2][i], x + k, z[2]);
        yuv[k] = vision::rgb_to_yuv({r, g, bl});
      }
      uint8_t* o = out + (size_t(y) * size_t(w) + size_t(x)) * 2;
      auto q = [](double v) { return uint8_t(std::clamp(std::lround(v), 0l, 255l)); };
      o[0] = q(yuv[0].y);
      o[1] = q(0.5 * (yuv[0].u + yuv[1].u));
      o[2] = q(yuv[1].y);
      o[3] = q(0.5 * (yuv[0].v + yuv[1].v));
    }
  }
}

}  // namespace tandem::render::detail
