// Shared internals of the renderer: frame buffers, motion over the exposure, primitives.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "tandem/render/random.hpp"
#include "tandem/render/scene.hpp"

namespace tandem::render::detail {

using Vec3f = Eigen::Vector3f;

// Per-pixel buffers, reused from frame to frame.
struct Buffers {
  int w = 0, h = 0;
  // Unit bearings (camera frame) at pixel centres, with a one-pixel border:
  // pixel (x, y) at ((y + 1) * (w + 2) + x + 1) * 3, for x in -1..w, y in -1..h.
  std::vector<float> bearing;
  // The largest angle (rad) between the bearings of two diagonally adjacent pixels: no ray
  // sampled within a pixel lies farther than this from its centre's bearing.
  double ray_step_rad = 0;
  std::array<std::vector<float>, 3> plane;  // radiance, e-/s, R G B
  std::array<std::vector<float>, 3> tmp;
  // Rectangles (x0, y0, x1, y1, inclusive) this frame computes: the output region, the
  // region plus the PSF's radius, and that plus the far field's motion blur.
  Eigen::Vector4i region, psf, far;

  const float* bearing_px(int x, int y) const {
    return &bearing[(size_t(y + 1) * size_t(w + 2) + size_t(x + 1)) * 3];
  }
  // Bilinear bearing at (x + dx, y + dy), |dx|, |dy| <= 0.5 (not renormalised: the error
  // is below 1e-6 of a pixel's angle).
  Vec3f bearing_at(int x, int y, float dx, float dy) const {
    const int x0 = dx < 0 ? x - 1 : x, y0 = dy < 0 ? y - 1 : y;
    const float fx = dx < 0 ? 1.0f + dx : dx, fy = dy < 0 ? 1.0f + dy : dy;
    const float* a = bearing_px(x0, y0);
    const float* b = a + 3;
    const float* c = bearing_px(x0, y0 + 1);
    const float* d = c + 3;
    Vec3f r;
    for (int k = 0; k < 3; ++k) {
      const float top = a[k] + fx * (b[k] - a[k]);
      const float bot = c[k] + fx * (d[k] - c[k]);
      r[k] = top + fy * (bot - top);
    }
    return r;
  }
};

// A pose at mid-exposure moving with a constant twist: pose(tau) for tau in seconds.
inline Eigen::Isometry3d pose_at(const Eigen::Isometry3d& mid, const Twist& tw, double tau) {
  Eigen::Isometry3d p = mid;
  const double angle = tw.angular_rad_s.norm() * tau;
  if (angle != 0.0) {
    p.linear() =
        Eigen::AngleAxisd(angle, tw.angular_rad_s.normalized()).toRotationMatrix() * mid.linear();
  }
  p.translation() = mid.translation() + tw.linear_m_s * tau;
  return p;
}

// Per-channel factor turning albedo * shading into electrons per second.
inline Vec3f radiance_scale(const Scene& s) {
  Vec3f k;
  for (int c = 0; c < 3; ++c) {
    k[c] = float(s.sensor.electrons_per_s * s.lighting.scale * s.lighting.colour[c] *
                 s.sensor.channel_gain[c]);
  }
  return k;
}

// Conservative pixel rectangle of a sphere (camera frame); false if not in view.
bool sphere_rect(const camera::CameraModel& cam, const Eigen::Vector3d& c, double r, int* x0,
                 int* y0, int* x1, int* y1);

// Far field: room and clutter, at the mid-exposure camera pose, into b.plane.
void render_room(const Scene& s, const Eigen::Isometry3d& world_from_camera, Buffers* b);
void render_clutter(const Scene& s, const Eigen::Isometry3d& world_from_camera,
                    const std::vector<ClutterObject>& objects, Buffers* b);
// Random clutter in the camera's view. `keep_out` is the leader's pixel rectangle
// (x0, y0, x1, y1) or empty (x0 > x1); `min_distance_m` the nearest allowed depth.
std::vector<ClutterObject> place_clutter(const Scene& s, Rng* rng, const Eigen::Vector4i& keep_out,
                                         double min_distance_m);

// Near field: the leader, ray-cast at the sub-frame times `tau` (s), over the far field
// already in b.plane. Returns per ball (left, middle, right) the sample counts
// {hit, frontmost}.
struct NearResult {
  std::array<double, 3> hit{0, 0, 0}, front{0, 0, 0};
  Eigen::Vector4i rect{0, 0, -1, -1};  // pixels touched
};
NearResult render_leader(const Scene& s, const std::vector<double>& tau, Buffers* b);
// The leader's pixel rectangle at mid-exposure (balls and hull), or empty.
Eigen::Vector4i leader_rect(const Scene& s);

// Image-space motion blur of the far field along `shift_px` (total motion over exposure).
void line_blur(const Eigen::Vector2d& shift_px, Buffers* b);
// Gaussian point-spread function, separable.
void gaussian_blur(double sigma_px, Buffers* b);
// Sensor: radiance -> 8-bit Bayer or YUYV.
void expose(const Scene& s, const std::vector<float>& column_fpn_dn10, Rng* rng, const Buffers& b,
            uint8_t* out);

}  // namespace tandem::render::detail
