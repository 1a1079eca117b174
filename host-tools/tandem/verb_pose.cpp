// tandem pose: the detector and the PoseEstimator over frames and directories of frames
// (docs/pose.md §9). One process, frames streamed in name order: the follower's position
// relative to the leader's pattern, the relative yaw, every P3P candidate, the status and
// the time spent, one line (JSON with --json) per frame; a summary on stderr.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "annotate_output.hpp"
#include "detection_json.hpp"
#include "frame_inputs.hpp"
#include "pose_truth.hpp"
#include "tandem/camera/camera_model.hpp"
#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/pose/pose_estimator.hpp"
#include "tandem/pose/relative_pose.hpp"
#include "tandem/vision/detector.hpp"
#include "verbs.hpp"
#include "vision_options.hpp"

namespace tandem::cli {

namespace {

constexpr int kUsageError = 2;
constexpr double kDeg = 180.0 / M_PI;

struct PoseArgs {
  std::vector<std::string> inputs;
  std::string camera, pattern, extrinsics, bayer, lut;
  std::string subpixel = "chords", centre = "subpixel", solver = "inscribed-angle";
  double rate_hz = 60;
  bool json = false, track = false, no_history = false;
  std::string annotate, white_balance;  // --annotate DIR, --white-balance
  bool truth = false;                   // --truth: RMSE table against FRAME.json
};

nlohmann::json v3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json position_json(const pose::RelativePose& p) {
  return {{"pattern_m", v3(p.follower_in_pattern_m)}, {"paper_m", v3(p.follower_in_paper_m)}};
}

nlohmann::json candidate_json(const pose::PoseCandidate& c, const geometry::MarkerPattern& pattern,
                              const geometry::CameraMount& mount) {
  Eigen::Isometry3d camera_from_pattern = Eigen::Isometry3d::Identity();
  camera_from_pattern.linear() = c.camera_from_pattern.R;
  camera_from_pattern.translation() = c.camera_from_pattern.t;
  const pose::RelativePose p = pose::relative_pose(camera_from_pattern, pattern, mount);
  const pose::Plausibility& q = c.plausibility;
  nlohmann::json continuity = nullptr;
  if (c.continuity_m >= 0) {
    continuity = {{"m", c.continuity_m}, {"deg", c.continuity_rad * kDeg}};
  }
  return {{"position", position_json(p)},
          {"relative_yaw_rad", p.relative_yaw_rad},
          {"relative_yaw_deg", p.relative_yaw_rad * kDeg},
          {"marker_of", {c.marker_of[0], c.marker_of[1], c.marker_of[2]}},
          {"sorted_assignment", c.sorted_assignment},
          {"plausible", c.plausible()},
          {"distance_m", q.distance_m},
          {"tilt_deg", q.tilt_rad * kDeg},
          {"view_angle_deg", q.view_angle_rad * kDeg},
          {"in_range", q.in_range},
          {"upright", q.upright},
          {"from_behind", q.from_behind},
          {"reprojection_px", c.reprojection_px},
          {"reprojects", c.reprojects},
          {"radius_error_px", c.radius_error_px},
          {"radius_ok", c.radius_ok},
          {"continuity", continuity}};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(mid), v.end());
  return v[mid];
}

}  // namespace

void add_pose(CLI::App& app, Context& ctx) {
  static PoseArgs a;
  auto* v = app.add_subcommand(
      "pose", "Follower pose relative to the leader's pattern from frames (detector + P3P)");
  v->add_option("FRAME_OR_DIR", a.inputs, "Frame files or directories of frames (name order)")
      ->required();
  v->add_option("--camera", a.camera, "camera_info YAML (its image size is the frame size)")
      ->required();
  v->add_option("--pattern", a.pattern, "Marker pattern YAML (default: the paper's triangle)");
  v->add_option("--extrinsics,--mount", a.extrinsics,
                "Camera mount YAML (default: the paper's 90-degree mount)");
  v->add_option("--bayer", a.bayer,
                "Bayer phase (RGGB, GRBG, GBRG, BGGR); default: from the file, else RGGB");
  v->add_option("--lut", a.lut,
                "Colour LUT (lut.bin from calibrate-color); default: the built-in colour model");
  v->add_option("--subpixel", a.subpixel, "Detector sub-pixel centre method: chords or centroid")
      ->capture_default_str();
  v->add_option("--centre", a.centre,
                "Ball centres given to P3P: subpixel (area centroid) or bbox (bounding-box centre)")
      ->capture_default_str();
  v->add_option("--solver", a.solver, "P3P solver: inscribed-angle or lambda-twist")
      ->capture_default_str();
  v->add_option("--rate-hz", a.rate_hz,
                "Frame rate (Hz): the previous pose is 1 / rate old for the continuity gate")
      ->capture_default_str();
  v->add_flag("--track", a.track, "Detector tracking: search near the previous frame's markers");
  v->add_flag("--no-history", a.no_history,
              "Every frame alone: no previous pose for continuity (unrelated frames)");
  v->add_flag("--json", a.json, "One JSON object per line");
  v->add_option("--annotate", a.annotate, "Write DIR/<frame>.png: upright view, markers, pose");
  v->add_option("--white-balance", a.white_balance, "For --annotate: grey-world, raw or R,G,B");
  v->add_flag("--truth", a.truth, "Compare with FRAME.json beside each frame: RMSE/std/max table");
  v->callback([&ctx] {
    // Configuration first: any error here is a usage error, before any frame is read.
    imageio::FrameOptions fo;
    vision::ColorLut lut;
    vision::DetectorConfig dcfg;
    pose::PoseEstimatorConfig pcfg;
    camera::CameraModel cam;
    geometry::MarkerPattern pattern = geometry::MarkerPattern::paper();
    geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
    try {
      cam = load_yaml_file(a.camera, camera::parse_camera_info_yaml);
      if (!a.pattern.empty()) pattern = load_yaml_file(a.pattern, geometry::parse_pattern_yaml);
      if (!a.extrinsics.empty()) mount = load_yaml_file(a.extrinsics, geometry::parse_mount_yaml);
      fo.width = cam.intrinsics().width;
      fo.height = cam.intrinsics().height;
      if ((fo.width & 1) || (fo.height & 1)) {
        throw Failure(a.camera + ": image size " + std::to_string(fo.width) + "x" +
                      std::to_string(fo.height) + " must be even (Bayer cells)");
      }
      fo.bayer = parse_bayer_option(a.bayer);
      lut = load_color_lut(a.lut);
      dcfg.subpixel = parse_subpixel_option(a.subpixel);
      // The detector's sub-pixel centre estimates the silhouette's area centroid; the
      // estimator models the ball-centre bias for the kind of centre it is given.
      if (a.centre == "subpixel") {
        pcfg.blob_centre = pose::BlobCentre::kCentroid;
      } else if (a.centre == "bbox") {
        pcfg.blob_centre = pose::BlobCentre::kBoundingBox;
      } else {
        throw Failure("--centre: expected subpixel or bbox, got '" + a.centre + "'");
      }
      if (a.solver == "inscribed-angle") {
        pcfg.solver = pose::P3PSolver::kInscribedAngle;
      } else if (a.solver == "lambda-twist") {
        pcfg.solver = pose::P3PSolver::kLambdaTwist;
      } else {
        throw Failure("--solver: expected inscribed-angle or lambda-twist, got '" + a.solver + "'");
      }
      if (!(a.rate_hz > 0) || !std::isfinite(a.rate_hz)) {
        throw Failure("--rate-hz must be a positive number of frames per second");
      }
    } catch (const Failure& e) {
      throw Failure(e.what(), kUsageError);
    }
    std::optional<pose::PoseEstimator> estimator;
    try {
      estimator.emplace(cam, pattern, mount, pcfg);
    } catch (const std::invalid_argument& e) {
      const std::string files = a.camera + (a.pattern.empty() ? "" : ", " + a.pattern) +
                                (a.extrinsics.empty() ? "" : ", " + a.extrinsics);
      throw Failure(files + ": " + e.what(), kUsageError);
    }
    vision::Detector det(fo.width, fo.height, lut, dcfg);
    const FrameAnnotator annotator(a.annotate, a.white_balance, mount, lut);
    PoseTruthTable truth_table;

    vision::Detection prev_detection;
    std::optional<Eigen::Isometry3d> history;  // the previous frame's pose, if it was ok
    const double age_s = 1.0 / a.rate_hz;
    int ok = 0, ambiguous = 0, no_solution = 0, no_detection = 0;
    std::vector<double> total_ms, detect_ms, pose_ms;
    auto on_frame = [&](const std::string& path, const imageio::Frame& frame, double load_ms) {
      using clock = std::chrono::steady_clock;
      const auto t0 = clock::now();
      const vision::Detection& d =
          a.track ? det.track(frame.view(), prev_detection) : det.detect(frame.view());
      const auto t1 = clock::now();
      prev_detection = d;
      // Three markers (detector ok or ambiguous): the estimator runs.
      const bool solved = d.count == 3 && d.status != vision::DetectionStatus::invalid_frame;
      pose::PoseEstimate est;
      const bool had_history = history.has_value();
      if (solved) {
        pose::PoseInput in;
        for (int i = 0; i < 3; ++i) {
          const vision::Marker& m = d.markers[size_t(i)];
          in.markers[size_t(i)].centre_px = pcfg.blob_centre == pose::BlobCentre::kCentroid
                                                ? Eigen::Vector2d(m.x_px, m.y_px)
                                                : Eigen::Vector2d(m.bbox_x_px, m.bbox_y_px);
          in.markers[size_t(i)].radius_px = m.radius_px;
        }
        in.previous_camera_from_pattern = history;
        in.previous_age_s = age_s;
        est = estimator->estimate(in);
      }
      const auto t2 = clock::now();
      const double det_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      const double p_ms = solved ? std::chrono::duration<double, std::milli>(t2 - t1).count() : 0;
      const double tot_ms = load_ms + det_ms + p_ms;

      // The frame's status: the detector's when it found no three markers; a detection
      // in doubt makes any pose ambiguous; else the estimator's.
      std::string status, reason;
      if (!solved) {
        status = vision::to_string(d.status);
        reason = "detector: " + std::to_string(d.count) + " of 3 markers";
      } else if (d.status == vision::DetectionStatus::ambiguous) {
        status = "ambiguous";
        reason = "detector: another round region could stand in for a ball";
        if (est.status != pose::PoseStatus::kOk) {
          reason += std::string("; pose: ") + std::string(pose::to_string(est.status)) +
                    (*est.reason ? std::string(", ") + est.reason : "");
        }
      } else {
        status = std::string(pose::to_string(est.status));
        reason = est.reason;
      }
      const bool pose_ok = status == "ok";
      if (a.truth)
        truth_table.add(path, pose_ok, est.pose.follower_in_pattern_m, est.pose.relative_yaw_rad);
      if (annotator.enabled()) {
        annotator.write(path, frame, d,
                        pose_text(path, status, reason, pose_ok, est.pose.follower_in_pattern_m,
                                  est.pose.relative_yaw_rad));
      }
      if (pose_ok) {
        ++ok;
      } else if (status == "ambiguous") {
        ++ambiguous;
      } else if (status == "no_solution") {
        ++no_solution;
      } else {
        ++no_detection;
      }
      // Continuity only from an ok pose one frame old: anything else resets it.
      if (pose_ok && !a.no_history) {
        history = est.pose.camera_from_pattern;
      } else {
        history.reset();
      }
      total_ms.push_back(tot_ms);
      detect_ms.push_back(det_ms);
      if (solved) pose_ms.push_back(p_ms);

      if (a.json) {
        nlohmann::json candidates = nlohmann::json::array();
        for (int k = 0; k < est.candidate_count; ++k) {
          candidates.push_back(candidate_json(est.candidates[size_t(k)], pattern, mount));
        }
        nlohmann::json j;
        j["file"] = path;
        j["format"] = vision::to_string(frame.format);
        j["status"] = status;
        if (!pose_ok) j["reason"] = reason;
        j["detection"] = {{"status", vision::to_string(d.status)},
                          {"count", d.count},
                          {"tracked", d.tracked},
                          {"markers", markers_json(d)}};
        j["position"] = pose_ok ? position_json(est.pose) : nlohmann::json(nullptr);
        j["relative_yaw_rad"] = pose_ok ? nlohmann::json(est.pose.relative_yaw_rad) : nullptr;
        j["relative_yaw_deg"] =
            pose_ok ? nlohmann::json(est.pose.relative_yaw_rad * kDeg) : nullptr;
        j["pose_status"] = solved ? nlohmann::json(pose::to_string(est.status)) : nullptr;
        j["selected"] = est.selected;
        j["plausible_poses"] = est.plausible_poses;
        j["previous_pose"] = solved && had_history;
        j["predicted_assignment"] = est.predicted_assignment;
        j["correspondence_fallback"] = est.correspondence_fallback;
        j["continuity_break"] = est.continuity_break;
        j["candidates"] = candidates;
        j["time_ms"] = {{"load", load_ms}, {"detect", det_ms}, {"pose", p_ms}, {"total", tot_ms}};
        std::cout << j.dump() << "\n";
      } else {
        std::cout << path << ": " << status;
        if (pose_ok) {
          const Eigen::Vector3d& p = est.pose.follower_in_pattern_m;
          std::cout << std::fixed << std::setprecision(3) << ", pattern (" << p.x() << ", " << p.y()
                    << ", " << p.z() << ") m, yaw " << std::setprecision(2)
                    << est.pose.relative_yaw_rad * kDeg << " deg";
        } else {
          std::cout << " (" << reason << ")";
        }
        if (solved) {
          std::cout << ", " << est.candidate_count << " candidates, " << est.plausible_poses
                    << " plausible";
        }
        std::cout << std::fixed << std::setprecision(3) << ", " << tot_ms << " ms\n";
      }
    };
    auto on_error = [&](const std::string&, const std::string&) {
      history.reset();
      prev_detection = vision::Detection{};
    };
    const FrameLoopCounts counts = for_each_frame(a.inputs, fo, "pose", a.json, on_frame, on_error);
    if (a.truth) truth_table.print(std::cout);
    const int inputs = counts.frames + counts.failed;
    std::cerr << "tandem pose: " << inputs << (inputs == 1 ? " input: " : " inputs: ") << ok
              << " ok, " << ambiguous << " ambiguous, " << no_solution << " no solution, "
              << no_detection << " without three markers, " << counts.failed << " unreadable";
    if (counts.frames > 0) {
      std::cerr << std::fixed << std::setprecision(3) << "; median per frame " << median(total_ms)
                << " ms (detect " << median(detect_ms) << ", pose " << median(pose_ms) << ")";
    }
    std::cerr << "\n";
    report_failed_inputs(counts, "pose", ctx);
  });
}

}  // namespace tandem::cli
