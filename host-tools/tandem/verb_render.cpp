// tandem render: one frame of the follower camera from a relative pose, with ground truth.
#include <cmath>
#include <fstream>
#include <iostream>

#include "frame_inputs.hpp"
#include "tandem/imageio/convert.hpp"
#include "tandem/imageio/image_files.hpp"
#include "tandem/render/renderer.hpp"
#include "verbs.hpp"
#include "vision_options.hpp"

namespace tandem::cli {

namespace {
struct RenderArgs {
  std::vector<double> pose{1.6, 0.0, 0.0};
  double yaw_deg = 0;
  std::vector<double> follower_tilt{0, 0}, leader_tilt{0, 0};
  std::vector<double> velocity{0, 0, 0}, rates{0, 0, 0}, leader_velocity{0, 0, 0},
      leader_rates{0, 0, 0};
  double exposure_ms = 5, psf_px = 1.0, read_noise_dn = 0.5, brightness = 1.0, ambient = 0.45;
  int clutter = 8;
  bool clutter_anywhere = false, no_pattern = false, no_hull = false, no_room = false;
  uint64_t seed = 1;
  std::string format = "RGGB";
  std::string camera, pattern, mount;
  std::string out, png, truth;
};

std::string replace_extension(const std::string& path, const std::string& ext) {
  const size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

}  // namespace

void add_render(CLI::App& app, Context& ctx) {
  static RenderArgs a;
  auto* v = app.add_subcommand(
      "render", "Render a follower-camera frame (raw Bayer PGM or YUYV) with ground-truth JSON");
  v->add_option("--pose", a.pose,
                "Follower body position X,Y,Z in the pattern frame (m; x back, y right, z up)")
      ->expected(3)
      ->delimiter(',')
      ->capture_default_str();
  v->add_option("--yaw", a.yaw_deg, "Relative yaw, follower minus leader (deg)")
      ->capture_default_str();
  v->add_option("--follower-tilt", a.follower_tilt, "Follower ROLL,PITCH (deg)")
      ->expected(2)
      ->delimiter(',');
  v->add_option("--leader-tilt", a.leader_tilt, "Leader ROLL,PITCH (deg)")
      ->expected(2)
      ->delimiter(',');
  v->add_option("--velocity", a.velocity, "Follower velocity VX,VY,VZ (world NED, m/s)")
      ->expected(3)
      ->delimiter(',');
  v->add_option("--rates", a.rates, "Follower body rates P,Q,R (FRD, rad/s)")
      ->expected(3)
      ->delimiter(',');
  v->add_option("--leader-velocity", a.leader_velocity, "Leader velocity (world NED, m/s)")
      ->expected(3)
      ->delimiter(',');
  v->add_option("--leader-rates", a.leader_rates, "Leader body rates (FRD, rad/s)")
      ->expected(3)
      ->delimiter(',');
  v->add_option("--exposure-ms", a.exposure_ms, "Exposure time (ms)")->capture_default_str();
  v->add_option("--psf-px", a.psf_px, "Optical blur, Gaussian sigma (px)")->capture_default_str();
  v->add_option("--read-noise-dn", a.read_noise_dn, "Read noise sigma (8-bit DN)")
      ->capture_default_str();
  v->add_option("--brightness", a.brightness, "Light level, times nominal")->capture_default_str();
  v->add_option("--ambient", a.ambient, "Ambient share of the shading")->capture_default_str();
  v->add_option("--clutter", a.clutter, "Random background objects")->capture_default_str();
  v->add_flag("--clutter-anywhere", a.clutter_anywhere, "Let clutter overlap the leader's image");
  v->add_flag("--no-pattern", a.no_pattern, "Leave the three balls out");
  v->add_flag("--no-hull", a.no_hull, "Leave the leader's hull out");
  v->add_flag("--no-room", a.no_room, "Black background instead of the room");
  v->add_option("--seed", a.seed, "Seed: clutter layout and noise")->capture_default_str();
  v->add_option("--format,--bayer", a.format, "RGGB, GRBG, GBRG, BGGR or YUYV")
      ->capture_default_str();
  v->add_option("--camera", a.camera, "camera_info YAML (default: the reference camera)");
  v->add_option("--pattern", a.pattern, "Marker pattern YAML (default: the paper's triangle)");
  v->add_option("--mount", a.mount, "Camera mount YAML (default: the paper's 90-degree mount)");
  v->add_option("--out", a.out, "Frame file: .pgm (Bayer) or raw YUYV")->required();
  v->add_option("--png", a.png, "Also write a viewable colour PNG (demosaiced, raw colours)");
  v->add_option("--truth", a.truth, "Ground-truth JSON (default: --out with .json)");
  v->callback([&ctx] {
    render::Scene s;
    vision::PixelFormat fmt;
    if (!vision::parse_pixel_format(a.format, &fmt)) {
      throw Failure("--format: unknown format '" + a.format + "' (RGGB, GRBG, GBRG, BGGR, YUYV)",
                    Exit::Usage);
    }
    if (!(a.exposure_ms >= 0) || !(a.psf_px >= 0) || !(a.read_noise_dn >= 0) ||
        !(a.brightness > 0)) {
      throw Failure("--exposure-ms, --psf-px and --read-noise-dn must be >= 0, --brightness > 0",
                    Exit::Usage);
    }
    s.sensor.format = fmt;
    s.sensor.exposure_s = a.exposure_ms * 1e-3;
    s.sensor.psf_sigma_px = a.psf_px;
    s.sensor.read_noise_dn10 = 4.0 * a.read_noise_dn;
    s.lighting.scale = a.brightness * 0.005 / std::max(1e-4, s.sensor.exposure_s);
    s.lighting.ambient = a.ambient;
    s.clutter.count = a.clutter;
    s.clutter.keep_out_leader = !a.clutter_anywhere;
    s.show_pattern = !a.no_pattern;
    s.show_hull = !a.no_hull;
    s.show_room = !a.no_room;
    s.seed = a.seed;
    if (!a.camera.empty()) s.camera = load_yaml_file(a.camera, camera::parse_camera_info_yaml);
    if (!a.pattern.empty()) s.pattern = load_yaml_file(a.pattern, geometry::parse_pattern_yaml);
    geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
    if (!a.mount.empty()) mount = load_yaml_file(a.mount, geometry::parse_mount_yaml);
    const double deg = M_PI / 180.0;
    render::RelativePose p;
    p.follower_in_pattern_m = Eigen::Vector3d(a.pose[0], a.pose[1], a.pose[2]);
    p.relative_yaw_rad = a.yaw_deg * deg;
    p.follower_roll_rad = a.follower_tilt[0] * deg;
    p.follower_pitch_rad = a.follower_tilt[1] * deg;
    p.leader_roll_rad = a.leader_tilt[0] * deg;
    p.leader_pitch_rad = a.leader_tilt[1] * deg;
    p.follower_velocity_m_s = Eigen::Vector3d(a.velocity[0], a.velocity[1], a.velocity[2]);
    p.follower_rates_rad_s = Eigen::Vector3d(a.rates[0], a.rates[1], a.rates[2]);
    p.leader_velocity_m_s =
        Eigen::Vector3d(a.leader_velocity[0], a.leader_velocity[1], a.leader_velocity[2]);
    p.leader_rates_rad_s = Eigen::Vector3d(a.leader_rates[0], a.leader_rates[1], a.leader_rates[2]);
    render::set_relative_pose(&s, p, mount);

    render::Renderer r;
    render::GroundTruth truth;
    std::vector<uint8_t> frame;
    try {
      frame = r.render(s, &truth);
    } catch (const std::invalid_argument& e) {
      throw Failure(e.what());
    }
    const int w = s.camera.intrinsics().width, h = s.camera.intrinsics().height;
    try {
      if (vision::is_bayer(fmt)) {
        imageio::write_pgm(a.out, frame.data(), w, h,
                           {std::string("tandem render bayer=") + vision::to_string(fmt) +
                            " seed=" + std::to_string(a.seed)});
      } else {
        imageio::write_raw(a.out, frame.data(), frame.size());
      }
      if (!a.png.empty()) {
        const std::vector<uint8_t> rgb = vision::is_bayer(fmt)
                                             ? imageio::demosaic(frame.data(), w, h, fmt)
                                             : imageio::yuyv_to_rgb(frame.data(), w, h);
        imageio::write_png(a.png, rgb.data(), w, h, 3);
      }
    } catch (const imageio::ImageError& e) {
      throw Failure(e.what());
    }
    const std::string truth_path = a.truth.empty() ? replace_extension(a.out, ".json") : a.truth;
    std::ofstream tj(truth_path);
    if (!(tj << render::to_json(truth).dump(2) << "\n"))
      throw Failure(truth_path + ": cannot write");
    std::cout << a.out << ": " << w << "x" << h << " " << vision::to_string(fmt) << ", "
              << truth.visible_balls() << " balls visible, truth in " << truth_path << "\n";
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
