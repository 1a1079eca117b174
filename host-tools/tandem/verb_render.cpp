// tandem render: one frame of the follower camera from a relative pose, with ground truth.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "frame_inputs.hpp"
#include "render_outputs.hpp"
#include "tandem/imageio/convert.hpp"
#include "tandem/imageio/image_files.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenario_grid.hpp"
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
  bool raw_view = false, overwrite = false;
  std::string sequence, grid_cell;
  double rate_hz = 60;
};

std::string replace_extension(const std::string& path, const std::string& ext) {
  const size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

// The frame's look: sensor, light, clutter, what is shown, seed (the options in --help order).
void add_scene_options(CLI::App* v, RenderArgs& a) {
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
}

// The files, the geometry YAMLs, and the sequence or grid-cell modes.
void add_output_options(CLI::App* v, RenderArgs& a) {
  v->add_option("--format,--bayer", a.format, "RGGB, GRBG, GBRG, BGGR or YUYV")
      ->capture_default_str();
  v->add_option("--camera", a.camera, "camera_info YAML (default: the reference camera)");
  v->add_option("--pattern", a.pattern, "Marker pattern YAML (default: the paper's triangle)");
  v->add_option("--mount", a.mount, "Camera mount YAML (default: the paper's 90-degree mount)");
  v->add_option("--out", a.out,
                "Frame file: .pgm (Bayer), .png (grey Bayer mosaic) or raw YUYV; with "
                "--sequence a directory")
      ->required();
  v->add_option("--png", a.png,
                "Also write a viewable colour PNG (upright, grey-world white balance); with "
                "--sequence a directory");
  v->add_flag("--raw-view", a.raw_view,
              "--png as the camera sees it: raw colours, no balance, not turned upright");
  v->add_option("--sequence", a.sequence,
                "Render a sequence into the --out directory (f0000.pgm + f0000.json, ...): a "
                "trajectory CSV (t_s,x_m,y_m,z_m,yaw_deg) or hover, approach, sideways");
  v->add_option("--rate-hz", a.rate_hz, "Frame rate of a named --sequence motion")
      ->capture_default_str();
  v->add_flag("--overwrite", a.overwrite, "--sequence: replace existing frames and truth files");
  v->add_option("--grid-cell", a.grid_cell,
                "A frame of a scenario-grid cell (e.g. 'light 3000 K'; --seed picks the "
                "frame): the conditions bench_vision_grid uses");
  v->add_option("--truth", a.truth, "Ground-truth JSON (default: --out with .json)");
}

// Sensor, light and content of the scene from the options (exit 2 on a bad value).
render::Scene base_scene(const RenderArgs& a) {
  render::Scene s;
  vision::PixelFormat fmt;
  if (!vision::parse_pixel_format(a.format, &fmt)) {
    throw Failure("--format: unknown format '" + a.format + "' (RGGB, GRBG, GBRG, BGGR, YUYV)",
                  Exit::Usage);
  }
  if (!(a.exposure_ms >= 0) || !(a.psf_px >= 0) || !(a.read_noise_dn >= 0) || !(a.brightness > 0)) {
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
  return s;
}

constexpr double kDeg = M_PI / 180.0;

// The relative pose, tilts and motions of --pose, --yaw, --*-tilt, --*velocity, --*rates.
render::RelativePose relative_pose(const RenderArgs& a) {
  render::RelativePose p;
  p.follower_in_pattern_m = Eigen::Vector3d(a.pose[0], a.pose[1], a.pose[2]);
  p.relative_yaw_rad = a.yaw_deg * kDeg;
  p.follower_roll_rad = a.follower_tilt[0] * kDeg;
  p.follower_pitch_rad = a.follower_tilt[1] * kDeg;
  p.leader_roll_rad = a.leader_tilt[0] * kDeg;
  p.leader_pitch_rad = a.leader_tilt[1] * kDeg;
  p.follower_velocity_m_s = Eigen::Vector3d(a.velocity[0], a.velocity[1], a.velocity[2]);
  p.follower_rates_rad_s = Eigen::Vector3d(a.rates[0], a.rates[1], a.rates[2]);
  p.leader_velocity_m_s =
      Eigen::Vector3d(a.leader_velocity[0], a.leader_velocity[1], a.leader_velocity[2]);
  p.leader_rates_rad_s = Eigen::Vector3d(a.leader_rates[0], a.leader_rates[1], a.leader_rates[2]);
  return p;
}

// Renders a scene and writes its frame, view and truth files.
class FrameWriter {
 public:
  FrameWriter(const RenderArgs& a, const render::Scene& s, const geometry::CameraMount& mount)
      : a_(a), mount_(mount), w_(s.camera.intrinsics().width), h_(s.camera.intrinsics().height) {}
  int width() const { return w_; }
  int height() const { return h_; }

  render::GroundTruth write(const render::Scene& scene, const std::string& out,
                            const std::string& png, const std::string& truth_path) {
    render::GroundTruth truth;
    std::vector<uint8_t> frame;
    try {
      frame = r_.render(scene, &truth);
    } catch (const std::invalid_argument& e) {
      throw Failure(e.what());
    }
    write_frame_file(out, frame, w_, h_, scene.sensor.format, scene.seed);
    if (!png.empty()) write_view_file(png, frame, w_, h_, scene.sensor.format, mount_, a_.raw_view);
    write_truth_file(truth_path, truth);
    return truth;
  }

 private:
  const RenderArgs& a_;
  const geometry::CameraMount& mount_;
  render::Renderer r_;
  int w_, h_;
};

// --grid-cell: the cell's scene in place of the options' (exit 2 for an unknown cell).
render::Scene grid_cell_scene(const RenderArgs& a) {
  const auto cells = render::scenario_grid_cells();
  auto it = std::find_if(cells.begin(), cells.end(),
                         [&a](const render::GridCell& c) { return c.name == a.grid_cell; });
  if (it == cells.end()) {
    throw Failure("--grid-cell: unknown cell '" + a.grid_cell + "' (e.g. 'light 3000 K')",
                  Exit::Usage);
  }
  return render::grid_scene(render::draw_grid_conditions(*it, a.seed), a.seed, !a.no_pattern);
}

// `fmt` is --format's (a --grid-cell scene keeps the frame format of the options).
void render_single(const RenderArgs& a, const render::Scene& s, vision::PixelFormat fmt,
                   FrameWriter& fw) {
  const std::string truth_path = a.truth.empty() ? replace_extension(a.out, ".json") : a.truth;
  const render::GroundTruth truth = fw.write(s, a.out, a.png, truth_path);
  std::cout << a.out << ": " << fw.width() << "x" << fw.height() << " " << vision::to_string(fmt)
            << ", " << truth.visible_balls() << " balls visible, truth in " << truth_path << "\n";
}

// Pose i of a sequence: velocity and yaw rate from the neighbours (motion blur); pattern
// axes (x back, y right, z up) to world NED with the leader facing north: x and z negated.
render::RelativePose sequence_pose(const std::vector<TrajectoryPoint>& traj, size_t i,
                                   render::RelativePose rp) {
  const TrajectoryPoint& q = traj[i];
  const TrajectoryPoint& q0 = traj[i > 0 ? i - 1 : i];
  const TrajectoryPoint& q1 = traj[i + 1 < traj.size() ? i + 1 : i];
  const double span = q1.t_s - q0.t_s;
  rp.follower_in_pattern_m = Eigen::Vector3d(q.x_m, q.y_m, q.z_m);
  rp.relative_yaw_rad = q.yaw_deg * kDeg;
  if (span > 0) {
    rp.follower_velocity_m_s =
        Eigen::Vector3d(-(q1.x_m - q0.x_m), q1.y_m - q0.y_m, -(q1.z_m - q0.z_m)) / span;
    rp.follower_rates_rad_s = Eigen::Vector3d(0, 0, (q1.yaw_deg - q0.yaw_deg) * kDeg / span);
  }
  return rp;
}

void render_sequence(const RenderArgs& a, const render::Scene& s, vision::PixelFormat fmt,
                     const render::RelativePose& p, const geometry::CameraMount& mount,
                     FrameWriter& fw) {
  if (!(a.rate_hz > 0)) throw Failure("--rate-hz must be > 0", Exit::Usage);
  const std::vector<TrajectoryPoint> traj = load_trajectory(a.sequence, a.rate_hz);
  const std::string ext = vision::is_bayer(fmt) ? ".pgm" : ".yuyv";
  const std::vector<std::string> paths = sequence_paths(a.out, ext, int(traj.size()), a.overwrite);
  if (!a.png.empty()) sequence_paths(a.png, ".png", 0, true);  // creates the directory
  int visible = 0;
  for (size_t i = 0; i < traj.size(); ++i) {
    render::Scene si = s;
    si.seed = a.seed + i;
    render::set_relative_pose(&si, sequence_pose(traj, i, p), mount);
    // Views go to the --png directory, not beside the frames (detect would read them).
    const std::string png =
        a.png.empty()
            ? ""
            : a.png + "/" +
                  std::filesystem::path(replace_extension(paths[i], ".png")).filename().string();
    visible +=
        fw.write(si, paths[i], png, replace_extension(paths[i], ".json")).visible_balls() == 3;
  }
  std::cout << a.out << ": " << traj.size() << " frames " << fw.width() << "x" << fw.height() << " "
            << vision::to_string(fmt) << " (f0000" << ext << " ...), " << visible
            << " with all three balls visible, one truth file each\n";
}

void run_render(const RenderArgs& a) {
  render::Scene s = base_scene(a);
  const vision::PixelFormat fmt = s.sensor.format;
  geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
  if (!a.mount.empty()) mount = load_yaml_file(a.mount, geometry::parse_mount_yaml);
  const render::RelativePose p = relative_pose(a);
  render::set_relative_pose(&s, p, mount);
  FrameWriter fw(a, s, mount);
  if (!a.grid_cell.empty()) s = grid_cell_scene(a);
  if (a.sequence.empty()) {
    render_single(a, s, fmt, fw);
  } else {
    render_sequence(a, s, fmt, p, mount, fw);
  }
}

}  // namespace

void add_render(CLI::App& app, Context& ctx) {
  static RenderArgs a;
  auto* v = app.add_subcommand(
      "render", "Render a follower-camera frame (raw Bayer PGM or YUYV) with ground-truth JSON");
  add_scene_options(v, a);
  add_output_options(v, a);
  v->callback([&ctx] {
    run_render(a);
    ctx.exit_code = Exit::Ok;
  });
}

}  // namespace tandem::cli
