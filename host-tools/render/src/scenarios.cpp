#include "tandem/render/scenarios.hpp"

#include <cmath>

#include "tandem/render/random.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/sphere_projection.hpp"

namespace tandem::render {

namespace {

constexpr double kDeg = M_PI / 180.0;

// Optics, sensor, lighting and clutter settings drawn for one frame or sequence.
void draw_conditions(Rng* rng, const HoverOptions& o, Scene* s) {
  s->camera = o.camera;
  s->sensor.format = o.format;
  s->sensor.psf_sigma_px = rng->uniform(o.psf_min_px, o.psf_max_px);
  s->sensor.exposure_s = rng->uniform(o.exposure_min_s, o.exposure_max_s);
  s->sensor.read_noise_dn10 = 4.0 * o.read_noise_dn8;
  // Auto-exposure keeps the image brightness within a band: the light scale compensates
  // the exposure time.
  const double brightness = rng->uniform(o.brightness_min, o.brightness_max);
  s->lighting.scale = brightness * 0.005 / s->sensor.exposure_s;
  for (int c = 0; c < 3; ++c)
    s->lighting.colour[c] = 1.0 + rng->uniform(-o.tint, o.tint);
  const double az = rng->uniform(0, 2 * M_PI), el = rng->uniform(55, 85) * kDeg;
  s->lighting.to_light_world =
      Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el));
  s->lighting.ambient = rng->uniform(0.35, 0.55);
  s->clutter.count = o.clutter;
  s->show_pattern = o.pattern;
  s->clutter.keep_out_leader = o.pattern;
}

bool balls_in_view(const Scene& s, int margin) {
  if (!s.show_pattern) return true;
  const Eigen::Isometry3d cl = s.world_from_camera.inverse() * s.world_from_leader;
  const Eigen::Vector3d balls[3] = {s.pattern.left, s.pattern.middle, s.pattern.right};
  const int w = s.camera.intrinsics().width, h = s.camera.intrinsics().height;
  for (const auto& b : balls) {
    const SphereSilhouette sil = sphere_silhouette(
        s.camera, cl * (s.pattern.leader_from_pattern * b), s.pattern.ball_radius_m, 64);
    if (!sil.valid) return false;
    // Motion over the exposure: a few pixels at most; keep a margin for it.
    if (sil.bbox_px[0] < margin || sil.bbox_px[1] < margin || sil.bbox_px[2] > w - 1 - margin ||
        sil.bbox_px[3] > h - 1 - margin) {
      return false;
    }
  }
  return true;
}

}  // namespace

Scene hover_scene(uint64_t seed, const HoverOptions& o) {
  Rng rng(seed * 0x2545F4914F6CDD1Dull + 17);
  Scene s;
  s.seed = seed;
  draw_conditions(&rng, o, &s);
  const double scale = o.distance_m / 1.6;
  for (int attempt = 0; attempt < 100; ++attempt) {
    RelativePose p;
    p.follower_in_pattern_m = Eigen::Vector3d(o.distance_m, rng.uniform(-1, 1) * o.offset_m * scale,
                                              rng.uniform(-1, 1) * o.offset_m * scale);
    p.relative_yaw_rad = rng.normal() * o.yaw_sd_deg * kDeg;
    p.follower_roll_rad = rng.normal() * o.tilt_sd_deg * kDeg;
    p.follower_pitch_rad = rng.normal() * o.tilt_sd_deg * kDeg;
    p.leader_roll_rad = rng.normal() * o.tilt_sd_deg * kDeg;
    p.leader_pitch_rad = rng.normal() * o.tilt_sd_deg * kDeg;
    for (int i = 0; i < 3; ++i) {
      p.follower_velocity_m_s[i] = rng.normal() * o.speed_sd_m_s;
      p.follower_rates_rad_s[i] = rng.normal() * o.rate_sd_rad_s;
      p.leader_velocity_m_s[i] = rng.normal() * o.leader_speed_sd_m_s;
      p.leader_rates_rad_s[i] = rng.normal() * o.leader_rate_sd_rad_s;
    }
    set_relative_pose(&s, p, o.mount);
    if (balls_in_view(s, o.edge_margin_px)) break;
  }
  return s;
}

HoverSequence::HoverSequence(uint64_t seed, const HoverOptions& o, double rate_hz)
    : seed_(seed), o_(o), rate_hz_(rate_hz) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 5);
  base_.seed = seed;
  draw_conditions(&rng, o, &base_);
  const double scale = o.distance_m / 1.6;
  // Hover wobble: a few centimetres and a few degrees of yaw and tilt at 0.2-0.8 Hz.
  const double amps[6] = {0.03 * scale,
                          0.5 * o.offset_m * scale,
                          0.5 * o.offset_m * scale,
                          0.5 * o.yaw_sd_deg * kDeg,
                          o.tilt_sd_deg * kDeg,
                          o.tilt_sd_deg * kDeg};
  for (int i = 0; i < 6; ++i) {
    amp_[i] = amps[i];
    freq_[i] = rng.uniform(0.2, 0.8);
    phase_[i] = rng.uniform(0, 2 * M_PI);
  }
  // Clutter fixed in the room for the whole sequence.
  Scene first = frame(0);
  first.clutter.count = o.clutter;
  first.extra_clutter.clear();
  base_.extra_clutter = random_clutter(first);
  base_.clutter.count = 0;
}

Scene HoverSequence::frame(int index) const {
  Scene s = base_;
  s.seed = seed_ * 1000003ull + uint64_t(index);
  const double t = index / rate_hz_;
  double v[6], dv[6];
  for (int i = 0; i < 6; ++i) {
    const double w = 2 * M_PI * freq_[i];
    v[i] = amp_[i] * std::sin(w * t + phase_[i]);
    dv[i] = amp_[i] * w * std::cos(w * t + phase_[i]);
  }
  RelativePose p;
  p.follower_in_pattern_m = Eigen::Vector3d(o_.distance_m + v[0], v[1], v[2]);
  p.relative_yaw_rad = v[3];
  p.follower_roll_rad = v[4];
  p.follower_pitch_rad = v[5];
  // The pattern frame has z up and the world z down, and its x is the leader's back:
  // world velocity = pattern velocity with x and z negated (leader at yaw 0, level).
  p.follower_velocity_m_s = Eigen::Vector3d(-dv[0], dv[1], -dv[2]);
  p.follower_rates_rad_s = Eigen::Vector3d(dv[4], dv[5], dv[3]);
  set_relative_pose(&s, p, o_.mount);
  return s;
}

}  // namespace tandem::render
