// Scenes for tests and benchmarks: the follower hovering behind the leader as in the
// paper's Table I experiment, with small relative motion, random lighting, optics and
// clutter; independent frames or a smooth 60 Hz sequence (for tracking).
#pragma once

#include <stdint.h>

#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/render/scene.hpp"

namespace tandem::render {

struct HoverOptions {
  double distance_m = 1.6;     // follower body x in the pattern frame
  double offset_m = 0.10;      // lateral/vertical offset range +-, scaled by distance / 1.6
  double yaw_sd_deg = 4.0;     // relative yaw
  double tilt_sd_deg = 2.0;    // roll and pitch of both drones
  double speed_sd_m_s = 0.15;  // follower velocity per axis
  double rate_sd_rad_s = 0.3;  // follower body rates per axis
  double leader_speed_sd_m_s = 0.05;
  double leader_rate_sd_rad_s = 0.1;
  double psf_min_px = 1.0, psf_max_px = 2.0;  // Gaussian sigma of the optics
  double exposure_min_s = 0.003, exposure_max_s = 0.008;
  double brightness_min = 0.6, brightness_max = 1.4;  // image brightness vs nominal
  double tint = 0.03;                                 // light colour, +- per channel
  double read_noise_dn8 = 0.5;
  int clutter = 8;
  bool pattern = true;  // false: leader without the balls, clutter anywhere
  vision::PixelFormat format = vision::PixelFormat::BayerRggb;
  int edge_margin_px = 6;  // every ball's silhouette at least this far inside the image
  camera::CameraModel camera = camera::CameraModel::reference();
  geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
};

// One independent frame; the pose is redrawn (deterministically) until all three balls
// are inside the image.
Scene hover_scene(uint64_t seed, const HoverOptions& options);

// A smooth hover over time: sums of sinusoids in position, yaw and tilt (velocities are
// their exact derivatives), fixed optics and clutter, fresh noise every frame.
class HoverSequence {
 public:
  HoverSequence(uint64_t seed, const HoverOptions& options, double rate_hz = 60.0);
  Scene frame(int index) const;

 private:
  uint64_t seed_;
  HoverOptions o_;
  double rate_hz_;
  Scene base_;
  double amp_[6], freq_[6], phase_[6];  // x, y, z (m), yaw, roll, pitch (rad)
};

}  // namespace tandem::render
