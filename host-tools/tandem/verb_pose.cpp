// tandem pose: the follower's FramePipeline (detector -> PoseEstimator, follower/pipeline)
// over frames and directories of frames (docs/pose.md §9). One process, frames streamed in
// name order: the follower's position relative to the leader's pattern, the relative yaw,
// every P3P candidate, the status and the time spent, one line (JSON with --json) per
// frame; a summary on stderr.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "annotate_output.hpp"
#include "detection_json.hpp"
#include "frame_inputs.hpp"
#include "pose_truth.hpp"
#include "tandem/camera/camera_model.hpp"
#include "tandem/follower/frame_pipeline.hpp"
#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/pose/pose_estimator.hpp"
#include "tandem/pose/relative_pose.hpp"
#include "verbs.hpp"
#include "vision_options.hpp"

namespace tandem::cli {

namespace {

constexpr Exit kUsageError = Exit::Usage;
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

void add_pose_options(CLI::App* v, PoseArgs& a) {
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
  v->add_option(
       "--solver", a.solver,
       "P3P solver: inscribed-angle, lambda-twist or ding (the last two: self-written baselines)")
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
}

// Options -> the pipeline's configuration; any error is a usage error (exit 2), raised
// before any frame is read.
follower::PipelineConfig pipeline_config(const PoseArgs& a, imageio::FrameOptions* fo) {
  follower::PipelineConfig c;
  c.camera = load_yaml_file(a.camera, camera::parse_camera_info_yaml);
  if (!a.pattern.empty()) c.pattern = load_yaml_file(a.pattern, geometry::parse_pattern_yaml);
  if (!a.extrinsics.empty()) c.mount = load_yaml_file(a.extrinsics, geometry::parse_mount_yaml);
  fo->width = c.camera.intrinsics().width;
  fo->height = c.camera.intrinsics().height;
  if ((fo->width & 1) || (fo->height & 1)) {
    throw Failure(a.camera + ": image size " + std::to_string(fo->width) + "x" +
                  std::to_string(fo->height) + " must be even (Bayer cells)");
  }
  fo->bayer = parse_bayer_option(a.bayer);
  c.lut = load_color_lut(a.lut);
  c.detector.subpixel = parse_subpixel_option(a.subpixel);
  // The detector's sub-pixel centre estimates the silhouette's area centroid; the
  // estimator models the ball-centre bias for the kind of centre it is given.
  if (a.centre == "subpixel") {
    c.centre = follower::CentreKind::Subpixel;
  } else if (a.centre == "bbox") {
    c.centre = follower::CentreKind::BoundingBox;
  } else {
    throw Failure("--centre: expected subpixel or bbox, got '" + a.centre + "'");
  }
  if (a.solver == "inscribed-angle") {
    c.pose.solver = pose::P3PSolver::InscribedAngle;
  } else if (a.solver == "lambda-twist") {
    c.pose.solver = pose::P3PSolver::LambdaTwist;
  } else if (a.solver == "ding") {
    c.pose.solver = pose::P3PSolver::Ding;
  } else {
    throw Failure("--solver: expected inscribed-angle, lambda-twist or ding, got '" + a.solver +
                  "'");
  }
  if (!(a.rate_hz > 0) || !std::isfinite(a.rate_hz)) {
    throw Failure("--rate-hz must be a positive number of frames per second");
  }
  c.track = a.track;
  c.use_history = !a.no_history;
  c.max_history_ms = 1.5e3 / a.rate_hz;  // the previous frame's pose only
  return c;
}

std::unique_ptr<follower::FramePipeline> make_pipeline(const PoseArgs& a,
                                                       const follower::PipelineConfig& c) {
  try {
    return std::make_unique<follower::FramePipeline>(c);
  } catch (const std::invalid_argument& e) {
    const std::string files = a.camera + (a.pattern.empty() ? "" : ", " + a.pattern) +
                              (a.extrinsics.empty() ? "" : ", " + a.extrinsics);
    throw Failure(files + ": " + e.what(), kUsageError);
  }
}

// The frame's status as this verb has always printed it, and why it has no pose.
struct StatusText {
  std::string status, reason;
};
StatusText status_text(const follower::FramePipelineResult& r) {
  const vision::Detection& d = r.detection;
  const pose::PoseEstimate& est = r.estimate;
  switch (r.status) {
    case follower::FrameStatus::InvalidFrame:
    case follower::FrameStatus::NoMarkers:
    case follower::FrameStatus::TooFewMarkers:
      return {vision::to_string(d.status),
              "detector: " + std::to_string(d.count) + " of 3 markers"};
    case follower::FrameStatus::AmbiguousMarkers: {
      std::string reason = "detector: another round region could stand in for a ball";
      if (est.status != pose::PoseStatus::Ok) {
        reason += std::string("; pose: ") + std::string(pose::to_string(est.status)) +
                  (*est.reason ? std::string(", ") + est.reason : "");
      }
      return {"ambiguous", reason};
    }
    default:
      return {std::string(pose::to_string(est.status)), est.reason};
  }
}

struct FrameTimes {
  double load_ms, detect_ms, pose_ms, total_ms;
};

void print_json(const std::string& path, const imageio::Frame& frame,
                const follower::FramePipelineResult& r, const StatusText& st, const FrameTimes& t,
                const follower::PipelineConfig& c) {
  const pose::PoseEstimate& est = r.estimate;
  const bool pose_ok = r.status == follower::FrameStatus::Ok;
  nlohmann::json candidates = nlohmann::json::array();
  for (int k = 0; k < est.candidate_count; ++k) {
    candidates.push_back(candidate_json(est.candidates[size_t(k)], c.pattern, c.mount));
  }
  nlohmann::json j;
  j["file"] = path;
  j["format"] = vision::to_string(frame.format);
  j["status"] = st.status;
  if (!pose_ok) j["reason"] = st.reason;
  j["detection"] = {{"status", vision::to_string(r.detection.status)},
                    {"count", r.detection.count},
                    {"tracked", r.detection.tracked},
                    {"markers", markers_json(r.detection)}};
  j["position"] = pose_ok ? position_json(est.pose) : nlohmann::json(nullptr);
  j["relative_yaw_rad"] = pose_ok ? nlohmann::json(est.pose.relative_yaw_rad) : nullptr;
  j["relative_yaw_deg"] = pose_ok ? nlohmann::json(est.pose.relative_yaw_rad * kDeg) : nullptr;
  j["pose_status"] = r.pose_ran ? nlohmann::json(pose::to_string(est.status)) : nullptr;
  j["selected"] = est.selected;
  j["plausible_poses"] = est.plausible_poses;
  j["previous_pose"] = r.pose_ran && r.had_history;
  j["predicted_assignment"] = est.predicted_assignment;
  j["correspondence_fallback"] = est.correspondence_fallback;
  j["continuity_break"] = est.continuity_break;
  j["candidates"] = candidates;
  j["time_ms"] = {
      {"load", t.load_ms}, {"detect", t.detect_ms}, {"pose", t.pose_ms}, {"total", t.total_ms}};
  std::cout << j.dump() << "\n";
}

void print_text(const std::string& path, const follower::FramePipelineResult& r,
                const StatusText& st, const FrameTimes& t) {
  const pose::PoseEstimate& est = r.estimate;
  std::cout << path << ": " << st.status;
  if (r.status == follower::FrameStatus::Ok) {
    const Eigen::Vector3d& p = est.pose.follower_in_pattern_m;
    std::cout << std::fixed << std::setprecision(3) << ", pattern (" << p.x() << ", " << p.y()
              << ", " << p.z() << ") m, yaw " << std::setprecision(2)
              << est.pose.relative_yaw_rad * kDeg << " deg";
  } else {
    std::cout << " (" << st.reason << ")";
  }
  if (r.pose_ran) {
    std::cout << ", " << est.candidate_count << " candidates, " << est.plausible_poses
              << " plausible";
  }
  std::cout << std::fixed << std::setprecision(3) << ", " << t.total_ms << " ms\n";
}

// Counts per status and the per-frame times, for the summary line.
struct PoseSummary {
  int ok = 0, ambiguous = 0, no_solution = 0, no_detection = 0;
  std::vector<double> total_ms, detect_ms, pose_ms;

  void add(const follower::FramePipelineResult& r, const FrameTimes& t) {
    switch (r.status) {
      case follower::FrameStatus::Ok:
        ++ok;
        break;
      case follower::FrameStatus::AmbiguousMarkers:
      case follower::FrameStatus::AmbiguousPose:
        ++ambiguous;
        break;
      case follower::FrameStatus::NoPose:
        ++no_solution;
        break;
      default:
        ++no_detection;
        break;
    }
    total_ms.push_back(t.total_ms);
    detect_ms.push_back(t.detect_ms);
    if (r.pose_ran) pose_ms.push_back(t.pose_ms);
  }

  void print(const FrameLoopCounts& counts) const {
    const int inputs = counts.frames + counts.failed;
    std::cerr << "tandem pose: " << inputs << (inputs == 1 ? " input: " : " inputs: ") << ok
              << " ok, " << ambiguous << " ambiguous, " << no_solution << " no solution, "
              << no_detection << " without three markers, " << counts.failed << " unreadable";
    if (counts.frames > 0) {
      std::cerr << std::fixed << std::setprecision(3) << "; median per frame " << median(total_ms)
                << " ms (detect " << median(detect_ms) << ", pose " << median(pose_ms) << ")";
    }
    std::cerr << "\n";
  }
};

// The two pipeline steps, timed apart; the capture time of frame i is i / rate.
const follower::FramePipelineResult& run_frame(follower::FramePipeline& pipeline,
                                               const imageio::Frame& frame, uint64_t capture_us,
                                               FrameTimes* t) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const vision::Detection& d = pipeline.detect(frame.view());
  const auto t1 = clock::now();
  const follower::FramePipelineResult& r = pipeline.solve(d, capture_us);
  const auto t2 = clock::now();
  t->detect_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  t->pose_ms = r.pose_ran ? std::chrono::duration<double, std::milli>(t2 - t1).count() : 0;
  t->total_ms = t->load_ms + t->detect_ms + t->pose_ms;
  return r;
}

// --truth and --annotate: the pose against FRAME.json, and the picture of the frame.
void record_truth_and_picture(const std::string& path, const imageio::Frame& frame,
                              const follower::FramePipelineResult& r, const StatusText& st,
                              PoseTruthTable* truth, const FrameAnnotator& annotator) {
  const bool pose_ok = r.status == follower::FrameStatus::Ok;
  const pose::RelativePose& p = r.estimate.pose;
  if (truth) truth->add(path, pose_ok, p.follower_in_pattern_m, p.relative_yaw_rad);
  if (annotator.enabled()) {
    annotator.write(path, frame, r.detection,
                    pose_text(path, st.status, st.reason, pose_ok, p.follower_in_pattern_m,
                              p.relative_yaw_rad));
  }
}

}  // namespace

void add_pose(CLI::App& app, Context& ctx) {
  static PoseArgs a;
  auto* v = app.add_subcommand(
      "pose", "Follower pose relative to the leader's pattern from frames (detector + P3P)");
  add_pose_options(v, a);
  v->callback([&ctx] {
    imageio::FrameOptions fo;
    follower::PipelineConfig config;
    try {
      config = pipeline_config(a, &fo);
    } catch (const Failure& e) {
      throw Failure(e.what(), kUsageError);
    }
    const std::unique_ptr<follower::FramePipeline> pipeline = make_pipeline(a, config);
    const FrameAnnotator annotator(a.annotate, a.white_balance, config.mount, config.lut);
    PoseTruthTable truth_table;
    PoseSummary summary;
    uint64_t index = 0;
    auto on_frame = [&](const std::string& path, const imageio::Frame& frame, double load_ms) {
      FrameTimes t{load_ms, 0, 0, 0};
      const uint64_t capture_us = uint64_t(std::llround(double(index++) * 1e6 / a.rate_hz));
      const follower::FramePipelineResult& r = run_frame(*pipeline, frame, capture_us, &t);
      const StatusText st = status_text(r);
      summary.add(r, t);
      record_truth_and_picture(path, frame, r, st, a.truth ? &truth_table : nullptr, annotator);
      if (a.json) {
        print_json(path, frame, r, st, t, config);
      } else {
        print_text(path, r, st, t);
      }
    };
    auto on_error = [&](const std::string&, const std::string&) {
      ++index;
      pipeline->reset();
    };
    const FrameLoopCounts counts = for_each_frame(a.inputs, fo, "pose", a.json, on_frame, on_error);
    if (a.truth) truth_table.print(std::cout);
    summary.print(counts);
    report_failed_inputs(counts, "pose", ctx);
  });
}

}  // namespace tandem::cli
