#include "tandem/render/scenario_grid.hpp"

#include <algorithm>
#include <cmath>

#include "tandem/render/random.hpp"
#include "tandem/render/scenarios.hpp"

namespace tandem::render {

namespace {

constexpr double kDeg = M_PI / 180.0;

// Planck's law up to a constant factor: spectral radiance at `nm` nanometres.
double planck(double nm, double kelvin) {
  const double x = 1.4388e7 / (nm * kelvin);  // hc / (lambda k T), lambda in nm
  return 1.0 / (std::pow(nm, 5.0) * std::expm1(x));
}

Eigen::Vector3d unit_from(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kDeg, el = elevation_deg * kDeg;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el)};
}

// A rotor-guard ring (radius 6 cm, 4 cm high) between the camera and one ball, 8 cm in
// front of it, its top edge across the ball's lower part: `fraction` of the diameter hidden.
Scene::GuardRing guard_in_front(const Scene& s, int ball, double fraction) {
  const Eigen::Vector3d balls[3] = {s.pattern.left, s.pattern.middle, s.pattern.right};
  const Eigen::Vector3d b = s.pattern.leader_from_pattern * balls[ball];
  const Eigen::Vector3d c = (s.world_from_leader.inverse() * s.world_from_camera).translation();
  const Eigen::Vector3d u = (c - b).normalized();
  const double d = 0.08;
  const Eigen::Vector3d w = b + d * u;  // on the line of sight to the ball's centre
  Eigen::Vector3d uh(u.x(), u.y(), 0.0);
  uh.normalize();
  Scene::GuardRing g;
  g.radius_m = 0.06;
  g.half_height_m = 0.02;
  // The ball's image seen at the wall's depth: radius r * |c - w| / |c - b|. Body z is
  // down: the top edge is the smaller z.
  const double r_at_wall = s.pattern.ball_radius_m * (c - w).norm() / (c - b).norm();
  const double z_top = w.z() + (1.0 - 2.0 * fraction) * r_at_wall;
  g.centre_leader_m = w - g.radius_m * uh;
  g.centre_leader_m.z() = z_top + g.half_height_m;
  return g;
}

// A frame-metering auto-exposure: the camera mostly sees the floor and the wall behind
// the leader, so the brightness scale makes their mean shading that of the reference
// scenario (light 55-85 deg up, ambient 0.45: about 0.84), within the exposure range the
// camera has (0.5x to 4x). Without it a light from behind the leader would leave the whole
// frame, not just the balls, in the dark.
double auto_exposure(const Scene& s) {
  const Lighting& l = s.lighting;
  auto shade = [&](const Eigen::Vector3d& n) {
    return l.ambient + l.diffuse * std::max(0.0, n.dot(l.to_light_world.normalized())) +
           l.fill * std::max(0.0, n.dot(l.fill_to_light_world.normalized()));
  };
  Eigen::Vector3d ahead = s.world_from_camera.linear() * Eigen::Vector3d::UnitZ();
  ahead.z() = 0;
  const Eigen::Vector3d wall = -ahead.normalized(), floor(0, 0, -1);  // inward normals, NED
  const double mean = 0.5 * (shade(wall) + shade(floor));
  return std::clamp(0.84 / mean, 0.5, 4.0);
}

}  // namespace

const char* to_string(GridFactor f) {
  switch (f) {
    case GridFactor::LightAzimuth:
      return "azimuth";
    case GridFactor::LightElevation:
      return "elevation";
    case GridFactor::FillLight:
      return "fill";
    case GridFactor::ExposureEv:
      return "exposure";
    case GridFactor::ColourTemperature:
      return "light";
    case GridFactor::SensorGain:
      return "gain";
    case GridFactor::BayerPhase:
      return "bayer";
    case GridFactor::MotionBlurPx:
      return "blur";
    case GridFactor::Occlusion:
      return "occlusion";
  }
  return "?";
}

Eigen::Vector3d light_colour(double kelvin) {
  const double nm[3] = {600, 540, 460};
  Eigen::Vector3d c;
  for (int i = 0; i < 3; ++i)
    c[i] = planck(nm[i], kelvin) / planck(nm[i], 5000.0);
  return c / c[1];
}

std::vector<GridCell> scenario_grid_cells() {
  std::vector<GridCell> cells;
  auto add = [&](GridFactor f, double level, const std::string& name) {
    cells.push_back({f, level, std::string(to_string(f)) + " " + name});
  };
  for (int az = 0; az < 360; az += 45)
    add(GridFactor::LightAzimuth, az, std::to_string(az) + " deg");
  for (int el : {10, 30, 50, 70, 90})
    add(GridFactor::LightElevation, el, std::to_string(el) + " deg");
  add(GridFactor::FillLight, 0, "off");
  add(GridFactor::FillLight, 1, "on");
  add(GridFactor::ExposureEv, -1, "-1 EV");
  add(GridFactor::ExposureEv, 0, "0 EV");
  add(GridFactor::ExposureEv, 1, "+1 EV");
  for (int k : {3000, 4000, 5000, 6500})
    add(GridFactor::ColourTemperature, k, std::to_string(k) + " K");
  for (int g : {1, 2, 4})
    add(GridFactor::SensorGain, g, std::to_string(g) + "x");
  const char* phases[4] = {"RGGB", "GRBG", "GBRG", "BGGR"};
  for (int p = 0; p < 4; ++p)
    add(GridFactor::BayerPhase, p, phases[p]);
  for (int b : {0, 3, 6})
    add(GridFactor::MotionBlurPx, b, std::to_string(b) + " px");
  add(GridFactor::Occlusion, 0, "none");
  add(GridFactor::Occlusion, 1, "one ball");
  return cells;
}

GridConditions draw_grid_conditions(const GridCell& cell, uint64_t seed) {
  Rng rng(seed * 0xD1B54A32D192ED03ull + 0x5bd1e995ull);
  GridConditions c;
  c.light_azimuth_deg = rng.uniform(0, 360);
  c.light_elevation_deg = rng.uniform(10, 90);
  c.fill_light = rng.uniform() < 0.5;
  c.exposure_ev = rng.uniform(-1, 1);
  c.colour_temperature_k = rng.uniform(3000, 6500);
  c.analog_gain = std::pow(2.0, rng.uniform(0, 2));
  const int phase = rng.below(4);
  c.motion_blur_px = rng.uniform(0, 6);
  c.occluded = rng.uniform() < 0.5;
  c.occluded_fraction = rng.uniform(0.1, 0.3);
  c.occluded_ball = rng.below(3);
  c.distance_m = rng.uniform(0.5, 3.0);
  int bayer = phase;
  switch (cell.factor) {
    case GridFactor::LightAzimuth:
      c.light_azimuth_deg = cell.level;
      break;
    case GridFactor::LightElevation:
      c.light_elevation_deg = cell.level;
      break;
    case GridFactor::FillLight:
      c.fill_light = cell.level != 0;
      break;
    case GridFactor::ExposureEv:
      c.exposure_ev = cell.level;
      break;
    case GridFactor::ColourTemperature:
      c.colour_temperature_k = cell.level;
      break;
    case GridFactor::SensorGain:
      c.analog_gain = cell.level;
      break;
    case GridFactor::BayerPhase:
      bayer = int(cell.level);
      break;
    case GridFactor::MotionBlurPx:
      c.motion_blur_px = cell.level;
      break;
    case GridFactor::Occlusion:
      c.occluded = cell.level != 0;
      break;
  }
  const vision::PixelFormat phases[4] = {
      vision::PixelFormat::BayerRggb, vision::PixelFormat::BayerGrbg,
      vision::PixelFormat::BayerGbrg, vision::PixelFormat::BayerBggr};
  c.format = phases[bayer];
  return c;
}

Scene grid_scene(const GridConditions& c, uint64_t seed, bool pattern) {
  HoverOptions o;
  o.distance_m = c.distance_m;
  o.speed_sd_m_s = o.rate_sd_rad_s = 0;  // the blur is set below
  o.leader_speed_sd_m_s = o.leader_rate_sd_rad_s = 0;
  o.pattern = pattern;
  o.format = c.format;
  o.brightness_min = o.brightness_max = 1.0;
  Scene s = hover_scene(seed, o);
  Rng rng(seed * 0x9FB21C651E98DF25ull + 3);
  Lighting& l = s.lighting;
  l.to_light_world = unit_from(c.light_azimuth_deg, c.light_elevation_deg);
  if (c.fill_light) {
    l.ambient = rng.uniform(0.25, 0.40);
    l.fill = rng.uniform(0.30, 0.50);
    l.fill_to_light_world =
        unit_from(c.light_azimuth_deg + 180 + rng.uniform(-60, 60), rng.uniform(20, 60));
  } else {
    l.ambient = rng.uniform(0.12, 0.25);
    l.fill = 0;
  }
  const Eigen::Vector3d tint = light_colour(c.colour_temperature_k);
  for (int i = 0; i < 3; ++i)
    l.colour[i] = tint[i] * (1.0 + rng.uniform(-0.03, 0.03));
  // Brightness: a frame-metering auto-exposure (auto_exposure()), then exposure_ev
  // around it (+-15 % metering error); the light dimmed by the gain so the image stays as
  // bright but noisier; read noise grows with the gain (about 7 DN10 at 4x, vision.md's
  // sensor).
  const double brightness =
      auto_exposure(s) * std::pow(2.0, c.exposure_ev) * rng.uniform(0.85, 1.15);
  l.scale = brightness * 0.005 / s.sensor.exposure_s / c.analog_gain;
  s.sensor.analog_gain = c.analog_gain;
  s.sensor.read_noise_dn10 = 2.0 * c.analog_gain;
  // Motion blur: the camera turns about an axis across the optical axis, so the image
  // moves by motion_blur_px over the exposure (f * omega * t_e near the centre).
  s.camera_twist = Twist{};
  s.leader_twist = Twist{};
  if (c.motion_blur_px > 0) {
    const double phi = rng.uniform(0, 2 * M_PI);
    const double omega =
        c.motion_blur_px / (s.camera.intrinsics().fx * std::max(1e-4, s.sensor.exposure_s));
    s.camera_twist.angular_rad_s =
        s.world_from_camera.linear() * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0) * omega;
  }
  if (c.occluded) s.extra_guards.push_back(guard_in_front(s, c.occluded_ball, c.occluded_fraction));
  return s;
}

}  // namespace tandem::render
