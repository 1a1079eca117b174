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
  std::vector<float> r0(size_t(w) + 2);
  for (int c = 0; c < 3; ++c) {
    const std::vector<float>& src = b->plane[size_t(c)];
    std::vector<float>& dst = b->tmp[size_t(c)];
    dst.assign(src.size(), 0.0f);
    for (int k = 0; k < taps; ++k) {
      const double f = double(k) / double(taps - 1) - 0.5;
      const double dx = shift.x() * f, dy = shift.y() * f;
      const int ix = int(std::floor(dx)), iy = int(std::floor(dy));
      const float fx = float(dx - ix), fy = float(dy - iy);
      for (int y = 0; y < h; ++y) {
        // The two source rows, shifted by ix and clamped at the edges.
        const float* s0 = &src[size_t(std::clamp(y + iy, 0, h - 1)) * size_t(w)];
        const float* s1 = &src[size_t(std::clamp(y + iy + 1, 0, h - 1)) * size_t(w)];
        for (int x = 0; x <= w; ++x) {
          const int xs = std::clamp(x + ix, 0, w - 1);
          r0[size_t(x)] = (1 - fy) * s0[xs] + fy * s1[xs];
        }
        float* o = &dst[size_t(y) * size_t(w)];
        for (int x = 0; x < w; ++x)
          o[x] += (1 - fx) * r0[size_t(x)] + fx * r0[size_t(x + 1)];
      }
    }
    const float inv = 1.0f / float(taps);
    for (float& v : dst)
      v *= inv;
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
  std::vector<float> line(size_t(w + 2 * rad));
  for (int c = 0; c < 3; ++c) {
    std::vector<float>& p = b->plane[size_t(c)];
    std::vector<float>& t = b->tmp[size_t(c)];
    t.resize(p.size());
    // Horizontal pass into t (edges clamped); taps outer, pixels inner so it vectorises.
    for (int y = 0; y < h; ++y) {
      const float* src = &p[size_t(y) * size_t(w)];
      for (int x = -rad; x < w + rad; ++x)
        line[size_t(x + rad)] = src[std::clamp(x, 0, w - 1)];
      float* dst = &t[size_t(y) * size_t(w)];
      std::fill(dst, dst + w, 0.0f);
      for (int i = 0; i <= 2 * rad; ++i) {
        const float kv = k[size_t(i)];
        const float* l = &line[size_t(i)];
        for (int x = 0; x < w; ++x)
          dst[x] += kv * l[x];
      }
    }
    // Vertical pass back into p.
    for (int y = 0; y < h; ++y) {
      float* dst = &p[size_t(y) * size_t(w)];
      std::fill(dst, dst + w, 0.0f);
      for (int i = -rad; i <= rad; ++i) {
        const float kv = k[size_t(i + rad)];
        const float* src = &t[size_t(std::clamp(y + i, 0, h - 1)) * size_t(w)];
        for (int x = 0; x < w; ++x)
          dst[x] += kv * src[x];
      }
    }
  }
}

void expose(const Scene& s, const std::vector<float>& fpn, Rng* rng, const Buffers& b,
            uint8_t* out) {
  const Sensor& sn = s.sensor;
  const int w = b.w, h = b.h;
  const float te = float(sn.exposure_s);
  const float gain = float(sn.analog_gain / sn.electrons_per_dn10);  // DN10 per electron
  const float photon_var = sn.photon_noise ? gain * gain : 0.0f;     // DN10^2 per electron
  const float read_var = float(sn.read_noise_dn10 * sn.read_noise_dn10);
  const float dark = float(sn.dark_dn10);
  const FastNormal& normal = FastNormal::instance();
  float z[3];
  int have = 0;
  auto deviate = [&]() {
    if (have == 0) {
      normal.three(rng->next(), z);
      have = 3;
    }
    return z[--have];
  };
  auto dn8 = [&](float radiance, int x) {
    const float ne = std::max(0.0f, radiance * te);
    const float mean = gain * ne + dark + fpn[size_t(x)];
    const float v = mean + std::sqrt(photon_var * ne + read_var) * deviate();
    const int dn10 = v <= 0.0f ? 0 : std::min(1023, int(v + 0.5f));  // ADC: round, clip
    return dn10 >> 2;
  };
  if (vision::is_bayer(sn.format)) {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        const int c = vision::bayer_channel(sn.format, x, y);
        out[i] = uint8_t(dn8(b.plane[size_t(c)][i], x));
      }
    }
    return;
  }
  // YUYV: a webcam-style output of the same sensor, every channel at every pixel (no
  // demosaic), converted to BT.601 limited range and subsampled 4:2:2.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; x += 2) {
      vision::Yuv yuv[2];
      for (int k = 0; k < 2; ++k) {
        const size_t i = size_t(y) * size_t(w) + size_t(x + k);
        const double r = dn8(b.plane[0][i], x + k), g = dn8(b.plane[1][i], x + k),
                     bl = dn8(b.plane[2][i], x + k);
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
