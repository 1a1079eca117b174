// Optics and sensor: far-field motion blur, Gaussian PSF, Bayer sampling, noise, ADC.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "float4.hpp"
#include "render_internal.hpp"
#include "tandem/vision/yuv.hpp"

namespace tandem::render::detail {

namespace {
// out[x] = (1 - f) * a[x] + f * b[x], x in 0..n-1 (`out` may be `a`'s or `b`'s row shifted).
void blend(const float* a, const float* b, float f, int n, float* out) {
  const float g = 1 - f;
  const Float4 g4 = splat(g), f4 = splat(f);
  int x = 0;
  for (; x + 4 <= n; x += 4)
    store4(out + x, g4 * load4(a + x) + f4 * load4(b + x));
  for (; x < n; ++x)
    out[x] = g * a[x] + f * b[x];
}

// acc[x] += (1 - f) * a[x] + f * a[x + 1], x in 0..n-1.
void add_blend(const float* a, float f, int n, float* acc) {
  const float g = 1 - f;
  const Float4 g4 = splat(g), f4 = splat(f);
  int x = 0;
  for (; x + 4 <= n; x += 4)
    store4(acc + x, load4(acc + x) + (g4 * load4(a + x) + f4 * load4(a + x + 1)));
  for (; x < n; ++x)
    acc[x] += g * a[x] + f * a[x + 1];
}

// One tap of the line blur: the far field shifted by (ix + fx, iy + fy) px, bilinear.
struct BlurTap {
  int ix, iy;
  float fx, fy;
};

// r0[x] = (1 - fy) * s0[xs] + fy * s1[xs], xs = clamp(x + ix, 0, w - 1), x in xa..xb - 1:
// the columns at the frame's edges, where the source column needs the clamp.
void blend_clamped(const float* s0, const float* s1, float fy, int ix, int w, int xa, int xb,
                   float* r0) {
  for (int x = xa; x < xb; ++x) {
    const int xs = std::clamp(x + ix, 0, w - 1);
    r0[x] = (1 - fy) * s0[xs] + fy * s1[xs];
  }
}

// Adds tap `t` of source rows y + iy, y + iy + 1 to `o` over x0..x1 (rows clamped at the
// frame's edges, columns too); `r0` holds the vertically blended row, x0..x1 + 1.
void add_tap(const std::vector<float>& src, int w, int h, int y, int x0, int x1, const BlurTap& t,
             float* r0, float* o) {
  const float* s0 = &src[size_t(std::clamp(y + t.iy, 0, h - 1)) * size_t(w)];
  const float* s1 = &src[size_t(std::clamp(y + t.iy + 1, 0, h - 1)) * size_t(w)];
  const float fy = t.fy, fx = t.fx;
  // Columns whose source x + ix needs no clamp: contiguous, so the loop vectorises.
  const int in0 = std::clamp(-t.ix, x0, x1 + 2), in1 = std::clamp(w - 1 - t.ix, in0 - 1, x1 + 1);
  blend_clamped(s0, s1, fy, t.ix, w, x0, in0, r0);
  if (in1 >= in0) blend(s0 + in0 + t.ix, s1 + in0 + t.ix, fy, in1 - in0 + 1, r0 + in0);
  blend_clamped(s0, s1, fy, t.ix, w, in1 + 1, x1 + 2, r0);
  add_blend(r0 + x0, fx, x1 - x0 + 1, o + x0);
}
}  // namespace

void line_blur(const Eigen::Vector2d& shift, Buffers* b) {
  const double len = shift.norm();
  if (len < 0.5) return;
  const int taps = int(std::ceil(len)) + 1;
  const int w = b->w, h = b->h;
  std::vector<BlurTap> tap(static_cast<size_t>(taps));
  for (int k = 0; k < taps; ++k) {
    const double f = double(k) / double(taps - 1) - 0.5;
    const double dx = shift.x() * f, dy = shift.y() * f;
    const int ix = int(std::floor(dx)), iy = int(std::floor(dy));
    tap[size_t(k)] = {ix, iy, float(dx - ix), float(dy - iy)};
  }
  // Output only where the PSF will read (b->psf); sources lie in b->far. Row by row, the
  // taps summed in order into the row while it is in cache.
  const int x0 = b->psf[0], x1 = b->psf[2], y0 = b->psf[1], y1 = b->psf[3];
  std::vector<float> r0(size_t(w) + 2);
  const float inv = 1.0f / float(taps);
  for (int c = 0; c < 3; ++c) {
    const std::vector<float>& src = b->plane[size_t(c)];
    std::vector<float>& dst = b->tmp[size_t(c)];
    dst.resize(src.size());
    for (int y = y0; y <= y1; ++y) {
      float* o = &dst[size_t(y) * size_t(w)];
      std::fill(o + x0, o + x1 + 1, 0.0f);
      for (const BlurTap& t : tap)
        add_tap(src, w, h, y, x0, x1, t, r0.data(), o);
      for (int x = x0; x <= x1; ++x)
        o[x] *= inv;
    }
    std::swap(b->plane[size_t(c)], b->tmp[size_t(c)]);
  }
}

namespace {
// dst[x] = sum over taps i (in order, from 0) of k[i] * src[i][x], x in 0..n-1 (`k4`: k
// in every lane): eight pixels at a time summed in registers, the same sums in the same
// order as tap by tap.
void taps_sum(const float* const* src, const float* k, const Float4* k4, int taps, int n,
              float* dst) {
  int x = 0;
  for (; x + 8 <= n; x += 8) {
    Float4 a = {0, 0, 0, 0}, b = {0, 0, 0, 0};
    for (int i = 0; i < taps; ++i) {
      const float* si = src[i] + x;
      a += k4[i] * load4(si);
      b += k4[i] * load4(si + 4);
    }
    store4(dst + x, a);
    store4(dst + x + 4, b);
  }
  for (; x < n; ++x) {
    float acc = 0;
    for (int i = 0; i < taps; ++i)
      acc += k[i] * src[i][x];
    dst[x] = acc;
  }
}

// line[i] = row[clamp(x0 + i, 0, w - 1)], i in 0..n-1: the row with its edges repeated.
void clamped_row(const float* row, int w, int x0, int n, float* line) {
  const int in0 = std::clamp(-x0, 0, n), in1 = std::clamp(w - x0, in0, n);
  for (int i = 0; i < in0; ++i)
    line[i] = row[0];
  std::memcpy(line + in0, row + x0 + in0, sizeof(float) * size_t(in1 - in0));
  for (int i = in1; i < n; ++i)
    line[i] = row[w - 1];
}

// The PSF's normalised taps, -rad..rad.
std::vector<float> gaussian_taps(double sigma, int rad) {
  std::vector<float> k(static_cast<size_t>(2 * rad + 1));
  double sum = 0;
  for (int i = -rad; i <= rad; ++i)
    sum += (k[size_t(i + rad)] = float(std::exp(-0.5 * i * i / (sigma * sigma))));
  for (float& v : k)
    v = float(v / sum);
  return k;
}
}  // namespace

void gaussian_blur(double sigma, Buffers* b) {
  if (sigma < 0.05) return;
  const int rad = int(std::ceil(3.0 * sigma));
  const int taps = 2 * rad + 1;
  const std::vector<float> k = gaussian_taps(sigma, rad);
  const int w = b->w, h = b->h;
  // Output b->region; the horizontal pass covers the rows the vertical one reads.
  const int x0 = b->region[0], x1 = b->region[2], y0 = b->region[1], y1 = b->region[3];
  const int hy0 = std::max(0, y0 - rad), hy1 = std::min(h - 1, y1 + rad);
  const int n = x1 - x0 + 1;
  std::vector<float> line(size_t(n + 2 * rad));
  std::vector<const float*> src(static_cast<size_t>(taps));
  std::vector<Float4> k4(static_cast<size_t>(taps));
  for (int i = 0; i < taps; ++i)
    k4[size_t(i)] = splat(k[size_t(i)]);
  // The horizontal pass's last `taps` rows (row r at (r - hy0) % taps): all the vertical
  // pass of one row reads, and it writes that row only once no later row needs it.
  std::vector<float> ring(size_t(taps) * size_t(n));
  auto ring_row = [&](int r) { return &ring[size_t((r - hy0) % taps) * size_t(n)]; };
  for (int c = 0; c < 3; ++c) {
    std::vector<float>& p = b->plane[size_t(c)];
    int next = hy0;  // the next row of the horizontal pass (edges clamped)
    for (int y = y0; y <= y1; ++y) {
      for (; next <= std::min(hy1, y + rad); ++next) {
        clamped_row(&p[size_t(next) * size_t(w)], w, x0 - rad, n + 2 * rad, line.data());
        for (int i = 0; i < taps; ++i)
          src[size_t(i)] = &line[size_t(i)];
        taps_sum(src.data(), k.data(), k4.data(), taps, n, ring_row(next));
      }
      // Vertical pass back into p.
      for (int i = -rad; i <= rad; ++i)
        src[size_t(i + rad)] = ring_row(std::clamp(y + i, 0, h - 1));
      taps_sum(src.data(), k.data(), k4.data(), taps, n, &p[size_t(y) * size_t(w) + size_t(x0)]);
    }
  }
}

namespace {
// The random bits of one pixel's three standard normal deviates: a hash of the frame's key
// and the pixel index, so a pixel's noise does not depend on which other pixels are drawn.
uint64_t pixel_bits(uint64_t key, size_t index) {
  uint64_t v = key + 0x9E3779B97F4A7C15ull * (uint64_t(index) + 1);
  v = (v ^ (v >> 30)) * 0xBF58476D1CE4E5B9ull;
  v = (v ^ (v >> 27)) * 0x94D049BB133111EBull;
  return v ^ (v >> 31);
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
  const FastNormal& normal = FastNormal::instance();
  if (vision::is_bayer(sn.format)) {  // one channel a pixel: only the first deviate
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        const int c = vision::bayer_channel(sn.format, x, y);
        out[i] = uint8_t(dn8(b.plane[size_t(c)][i], x, normal.nth(pixel_bits(key, i), 0)));
      }
    }
    return;
  }
  float z[3];
  // YUYV: a webcam-style output of the same sensor, every channel at every pixel (no
  // demosaic), converted to BT.601 limited range and subsampled 4:2:2.
  // YUYV pairs: the region widened to even x.
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0 & ~1; x <= x1; x += 2) {
      vision::Yuv yuv[2];
      for (int k = 0; k < 2; ++k) {
        const size_t i = size_t(y) * size_t(w) + size_t(x + k);
        normal.three(pixel_bits(key, i), z);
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
