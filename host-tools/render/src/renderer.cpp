#include "tandem/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render_internal.hpp"
#include "tandem/render/sphere_projection.hpp"

namespace tandem::render {

using detail::Buffers;

namespace {
// Buffers::ray_step_rad of a bearing table.
double max_ray_step(const Buffers& b) {
  double min_dot = 1;
  for (int y = -1; y < b.h; ++y) {
    for (int x = -1; x < b.w; ++x) {
      const float* p = b.bearing_px(x, y);
      const float* q = b.bearing_px(x + 1, y + 1);
      const float* r = b.bearing_px(x + 1, y);
      const float* u = b.bearing_px(x, y + 1);
      min_dot = std::min(min_dot, double(p[0]) * q[0] + double(p[1]) * q[1] + double(p[2]) * q[2]);
      min_dot = std::min(min_dot, double(r[0]) * u[0] + double(r[1]) * u[1] + double(r[2]) * u[2]);
    }
  }
  return std::acos(std::clamp(min_dot, -1.0, 1.0));
}
}  // namespace

struct Renderer::Impl {
  Buffers buf;
  bool have_camera = false;
  camera::CameraModel camera;
  std::vector<float> fpn;
  uint64_t fpn_seed = 0;
  double fpn_sigma = -1;
  std::vector<ClutterObject> clutter;

  void prepare(const Scene& s) {
    const auto& k = s.camera.intrinsics();
    const auto& d = s.camera.distortion();
    const auto& k0 = camera.intrinsics();
    const auto& d0 = camera.distortion();
    const bool same = have_camera && k.width == k0.width && k.height == k0.height &&
                      k.fx == k0.fx && k.fy == k0.fy && k.cx == k0.cx && k.cy == k0.cy &&
                      d.k1 == d0.k1 && d.k2 == d0.k2 && d.k3 == d0.k3 && d.p1 == d0.p1 &&
                      d.p2 == d0.p2;
    if (!same) {
      camera = s.camera;
      have_camera = true;
      buf.w = k.width;
      buf.h = k.height;
      buf.bearing.resize(size_t(k.width + 2) * size_t(k.height + 2) * 3);
      for (int y = -1; y <= k.height; ++y) {
        for (int x = -1; x <= k.width; ++x) {
          const Eigen::Vector3d b = s.camera.pixel_to_bearing(Eigen::Vector2d(x, y));
          float* o = &buf.bearing[(size_t(y + 1) * size_t(k.width + 2) + size_t(x + 1)) * 3];
          o[0] = float(b.x());
          o[1] = float(b.y());
          o[2] = float(b.z());
        }
      }
      buf.ray_step_rad = max_ray_step(buf);
      for (int c = 0; c < 3; ++c) {
        buf.plane[size_t(c)].assign(size_t(k.width) * size_t(k.height), 0.0f);
        buf.tmp[size_t(c)].assign(size_t(k.width) * size_t(k.height), 0.0f);
      }
      fpn_sigma = -1;
    }
    if (fpn_sigma != s.sensor.column_fpn_dn10 || fpn_seed != s.sensor.sensor_seed ||
        int(fpn.size()) != k.width) {
      Rng rng(s.sensor.sensor_seed ^ 0xF1F0F1F0ull);
      fpn.resize(size_t(k.width));
      for (float& v : fpn)
        v = float(rng.normal() * s.sensor.column_fpn_dn10);
      fpn_seed = s.sensor.sensor_seed;
      fpn_sigma = s.sensor.column_fpn_dn10;
    }
  }
};

Renderer::Renderer() : impl_(new Impl) {}
Renderer::~Renderer() {
  delete impl_;
}

size_t Renderer::frame_bytes(const Scene& s) {
  return size_t(s.camera.intrinsics().width) * size_t(s.camera.intrinsics().height) *
         size_t(vision::bytes_per_pixel(s.sensor.format));
}

const std::vector<float>& Renderer::radiance(int c) const {
  return impl_->buf.plane[size_t(c)];
}
const std::vector<ClutterObject>& Renderer::clutter() const {
  return impl_->clutter;
}

std::vector<uint8_t> Renderer::render(const Scene& scene, GroundTruth* truth) {
  std::vector<uint8_t> out(frame_bytes(scene));
  GroundTruth t = render(scene, out.data(), out.size());
  if (truth) *truth = t;
  return out;
}

namespace {
double yaw_of(const Eigen::Matrix3d& r) {
  return std::atan2(r(1, 0), r(0, 0));
}

// Image motion of a point 4 m along the optical axis over the exposure (far-field blur).
bool far_field_shift(const Scene& s, Eigen::Vector2d* shift) {
  const double te = std::max(0.0, s.sensor.exposure_s);
  const Eigen::Vector3d p_world = s.world_from_camera * Eigen::Vector3d(0, 0, 4.0);
  Eigen::Vector2d pa, pb;
  const bool ok =
      s.camera.project(
          detail::pose_at(s.world_from_camera, s.camera_twist, -0.5 * te).inverse() * p_world,
          &pa) &&
      s.camera.project(
          detail::pose_at(s.world_from_camera, s.camera_twist, 0.5 * te).inverse() * p_world, &pb);
  *shift = pb - pa;
  return ok;
}

Eigen::Vector4i grown(const Eigen::Vector4i& r, int by, int w, int h) {
  return {std::max(0, r[0] - by), std::max(0, r[1] - by), std::min(w - 1, r[2] + by),
          std::min(h - 1, r[3] + by)};
}

void set_rects(const Scene& s, Buffers* b) {
  const int w = b->w, h = b->h;
  b->region = s.region_px ? grown(*s.region_px, 0, w, h) : Eigen::Vector4i(0, 0, w - 1, h - 1);
  if (!vision::is_bayer(s.sensor.format)) {  // YUYV: whole pixel pairs
    b->region[0] &= ~1;
    b->region[2] |= 1;
  }
  const double sigma = s.sensor.psf_sigma_px;
  b->psf = grown(b->region, sigma < 0.05 ? 0 : int(std::ceil(3.0 * sigma)), w, h);
  Eigen::Vector2d shift;
  const int blur = far_field_shift(s, &shift) ? int(std::ceil(shift.norm())) + 2 : 0;
  b->far = grown(b->psf, blur, w, h);
}
// camera_from_leader at time tau (s) from mid-exposure.
Eigen::Isometry3d cam_from_leader(const Scene& s, double tau) {
  return detail::pose_at(s.world_from_camera, s.camera_twist, tau).inverse() *
         detail::pose_at(s.world_from_leader, s.leader_twist, tau);
}

// The sub-frame times over the exposure `te` (s): the image motion of the balls (or the
// hull), `*motion` in px, decides how many.
std::vector<double> subframe_times(const Scene& s, double te, double* motion) {
  const Eigen::Vector3d ball_pat[3] = {s.pattern.left, s.pattern.middle, s.pattern.right};
  const Eigen::Isometry3d cl_a = cam_from_leader(s, -0.5 * te), cl_b = cam_from_leader(s, 0.5 * te);
  *motion = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p =
        i < 3 ? s.pattern.leader_from_pattern * ball_pat[i] : Eigen::Vector3d::Zero();
    Eigen::Vector2d pa, pb;
    if (s.camera.project(cl_a * p, &pa) && s.camera.project(cl_b * p, &pb)) {
      *motion = std::max(*motion, (pb - pa).norm());
    }
  }
  const int n_sub = *motion < 0.1 ? 1 : std::clamp(int(std::ceil(*motion / 0.5)) + 1, 2, 16);
  std::vector<double> tau(static_cast<size_t>(n_sub));
  for (int i = 0; i < n_sub; ++i)
    tau[size_t(i)] = te * ((i + 0.5) / n_sub - 0.5);
  return tau;
}

// The truth of ball i (`pb` in the leader frame) over the exposure: the rendered blob is
// the mean of the sub-frame silhouettes; visibility from the near field's sample counts.
void ball_truth(const Scene& s, const Eigen::Vector3d& pb, const std::vector<double>& tau,
                double te, double hit, double front, BallTruth* bt) {
  const auto& k = s.camera.intrinsics();
  const double r = s.pattern.ball_radius_m;
  const Eigen::Vector3d c = cam_from_leader(s, 0.0) * pb;
  bt->centre_camera_m = c;
  bt->distance_m = c.norm();
  s.camera.project(c, &bt->centre_px);
  const SphereSilhouette sil = sphere_silhouette(s.camera, c, r);
  if (!sil.valid) return;
  bt->ellipse_centre_px = sil.ellipse_centre_px;
  bt->silhouette_centroid_px = sil.centroid_px;
  bt->radius_px = std::sqrt(sil.area_px2 / M_PI);
  bt->semi_axes_px = sil.semi_axes_n * k.fx;
  Eigen::Vector2d acc = Eigen::Vector2d::Zero();
  Eigen::Vector4d box = sil.bbox_px;
  std::vector<double> times = tau;
  times.push_back(-0.5 * te);
  times.push_back(0.5 * te);
  for (size_t j = 0; j < times.size(); ++j) {
    const SphereSilhouette sj = sphere_silhouette(s.camera, cam_from_leader(s, times[j]) * pb, r);
    if (!sj.valid) return;
    if (j < tau.size()) acc += sj.centroid_px;
    box = Eigen::Vector4d(std::min(box[0], sj.bbox_px[0]), std::min(box[1], sj.bbox_px[1]),
                          std::max(box[2], sj.bbox_px[2]), std::max(box[3], sj.bbox_px[3]));
  }
  bt->exposure_centroid_px = acc / double(tau.size());
  bt->bbox_px = box;
  bt->in_image = box[0] >= 0 && box[1] >= 0 && box[2] <= k.width - 1 && box[3] <= k.height - 1;
  bt->unoccluded_fraction = hit > 0 ? front / hit : 0.0;
  bt->visible = s.show_pattern && bt->in_image && bt->unoccluded_fraction >= 0.99;
}

// The frame's ground truth: image, exposure, the pattern's and the follower's pose, and
// (unless the scene turns it off) each ball's.
GroundTruth ground_truth(const Scene& s, const std::vector<double>& tau, double te, double motion,
                         int clutter_objects, const detail::NearResult& near) {
  const auto& k = s.camera.intrinsics();
  GroundTruth t;
  t.width = k.width;
  t.height = k.height;
  t.format = s.sensor.format;
  t.seed = s.seed;
  t.pattern_present = s.show_pattern;
  t.exposure_s = te;
  t.psf_sigma_px = s.sensor.psf_sigma_px;
  t.motion_blur_px = motion;
  t.subframes = int(tau.size());
  t.clutter_objects = clutter_objects;
  const Eigen::Isometry3d cp = cam_from_leader(s, 0.0) * s.pattern.leader_from_pattern;
  t.camera_from_pattern = cp;
  t.camera_in_pattern_m = cp.inverse().translation();
  if (s.world_from_follower) {
    const Eigen::Isometry3d wp = s.world_from_leader * s.pattern.leader_from_pattern;
    t.follower_in_pattern_m = wp.inverse() * s.world_from_follower->translation();
    double dy = yaw_of(s.world_from_follower->linear()) - yaw_of(s.world_from_leader.linear());
    t.relative_yaw_rad = std::remainder(dy, 2 * M_PI);
  }
  if (!s.ball_ground_truth) return t;
  static const char* kNames[3] = {"left", "middle", "right"};
  const Eigen::Vector3d ball_pat[3] = {s.pattern.left, s.pattern.middle, s.pattern.right};
  for (int i = 0; i < 3; ++i) {
    BallTruth& bt = t.balls[size_t(i)];
    bt.name = kNames[i];
    ball_truth(s, s.pattern.leader_from_pattern * ball_pat[i], tau, te, near.hit[size_t(i)],
               near.front[size_t(i)], &bt);
  }
  return t;
}

// The leader's pixel rectangle at mid-exposure, or empty when it is not drawn.
Eigen::Vector4i shown_leader_rect(const Scene& s) {
  const auto& k = s.camera.intrinsics();
  return s.show_pattern || s.show_hull ? detail::leader_rect(s)
                                       : Eigen::Vector4i(k.width, k.height, -1, -1);
}

// Clutter stays behind the leader (0.35 m beyond it), or beyond 0.5 m without one.
std::vector<ClutterObject> scene_clutter(const Scene& s, Rng* rng) {
  const bool leader_shown = s.show_pattern || s.show_hull;
  const double leader_dist = cam_from_leader(s, 0.0).translation().norm();
  return detail::place_clutter(s, rng, shown_leader_rect(s),
                               leader_shown ? leader_dist + 0.35 : 0.5);
}
}  // namespace

GroundTruth Renderer::render(const Scene& s, uint8_t* out, size_t out_bytes) {
  const auto& k = s.camera.intrinsics();
  if (k.width < 4 || k.height < 4 || (k.width & 1) || (k.height & 1)) {
    throw std::invalid_argument("render: image size must be even and at least 4x4");
  }
  if (out_bytes != frame_bytes(s)) throw std::invalid_argument("render: wrong output buffer size");
  impl_->prepare(s);
  Buffers& b = impl_->buf;
  set_rects(s, &b);
  Rng rng(s.seed);
  const double te = std::max(0.0, s.sensor.exposure_s);
  double motion = 0;
  const std::vector<double> tau = subframe_times(s, te, &motion);

  // Far field.
  impl_->clutter = scene_clutter(s, &rng);
  impl_->clutter.insert(impl_->clutter.end(), s.extra_clutter.begin(), s.extra_clutter.end());
  detail::render_room(s, s.world_from_camera, &b);
  detail::render_clutter(s, s.world_from_camera, impl_->clutter, &b);
  {
    // Far-field motion blur: the image motion of a point 4 m along the optical axis.
    Eigen::Vector2d shift;
    if (far_field_shift(s, &shift)) detail::line_blur(shift, &b);
  }
  // Near field, then optics, then the sensor.
  const detail::NearResult near = detail::render_leader(s, tau, &b);
  detail::gaussian_blur(s.sensor.psf_sigma_px, &b);
  detail::expose(s, impl_->fpn, &rng, b, out);
  return ground_truth(s, tau, te, motion, int(impl_->clutter.size()), near);
}

std::vector<ClutterObject> random_clutter(const Scene& s) {
  Rng rng(s.seed);
  return scene_clutter(s, &rng);
}

int GroundTruth::visible_balls() const {
  int n = 0;
  for (const auto& b : balls)
    n += b.visible ? 1 : 0;
  return n;
}

void set_relative_pose(Scene* s, const RelativePose& p, const geometry::CameraMount& mount) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  Eigen::Isometry3d wl = Eigen::Isometry3d::Identity();
  wl.linear() = (AngleAxisd(p.leader_pitch_rad, Vector3d::UnitY()) *
                 AngleAxisd(p.leader_roll_rad, Vector3d::UnitX()))
                    .toRotationMatrix();
  wl.translation() = default_leader_position();
  const Eigen::Isometry3d wp = wl * s->pattern.leader_from_pattern;
  Eigen::Isometry3d wf = Eigen::Isometry3d::Identity();
  wf.linear() = (AngleAxisd(p.relative_yaw_rad, Vector3d::UnitZ()) *
                 AngleAxisd(p.follower_pitch_rad, Vector3d::UnitY()) *
                 AngleAxisd(p.follower_roll_rad, Vector3d::UnitX()))
                    .toRotationMatrix();
  wf.translation() = wp * p.follower_in_pattern_m;
  s->world_from_leader = wl;
  s->world_from_follower = wf;
  s->world_from_camera = wf * mount.body_from_camera;
  const Vector3d omega_f = wf.linear() * p.follower_rates_rad_s;
  s->camera_twist.angular_rad_s = omega_f;
  s->camera_twist.linear_m_s =
      p.follower_velocity_m_s + omega_f.cross(wf.linear() * mount.body_from_camera.translation());
  s->leader_twist.angular_rad_s = wl.linear() * p.leader_rates_rad_s;
  s->leader_twist.linear_m_s = p.leader_velocity_m_s;
}

}  // namespace tandem::render
