// BT.601 limited-range ("studio swing") YCbCr, the encoding of V4L2 YUYV webcams.
// 8-bit values as doubles; Y in 16..235, U (Cb) and V (Cr) in 16..240 around 128.
#pragma once

namespace tandem::vision {

struct Yuv {
  double y, u, v;
};
struct Rgb {
  double r, g, b;
};

constexpr Yuv rgb_to_yuv(const Rgb& c) {
  return {16.0 + (65.481 * c.r + 128.553 * c.g + 24.966 * c.b) / 255.0,
          128.0 + (-37.797 * c.r - 74.203 * c.g + 112.0 * c.b) / 255.0,
          128.0 + (112.0 * c.r - 93.786 * c.g - 18.214 * c.b) / 255.0};
}

constexpr Rgb yuv_to_rgb(const Yuv& c) {
  const double y = 1.164383562 * (c.y - 16.0);
  return {y + 1.596026786 * (c.v - 128.0),
          y - 0.391762290 * (c.u - 128.0) - 0.812967647 * (c.v - 128.0),
          y + 2.017232143 * (c.u - 128.0)};
}

}  // namespace tandem::vision
