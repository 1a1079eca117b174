// tandem detect: the ball-marker detector over frames and directories of frames, one
// process, frames streamed; one line (JSON with --json) per frame.
#include <chrono>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "annotate_output.hpp"
#include "detection_json.hpp"
#include "detection_report.hpp"
#include "frame_inputs.hpp"
#include "tandem/vision/detector.hpp"
#include "verbs.hpp"
#include "vision_options.hpp"

namespace tandem::cli {

namespace {
struct DetectArgs {
  std::vector<std::string> inputs;
  std::string bayer, size = "640x480", lut, subpixel = "chords", annotate, white_balance, mount;
  std::string camera, pattern;
  bool json = false, track = false, report = false;
};
}  // namespace

void add_detect(CLI::App& app, Context& ctx) {
  static DetectArgs a;
  auto* v = app.add_subcommand("detect", "Detect the three-ball marker in frames (PGM, PNG, YUYV)");
  v->add_option("FRAME_OR_DIR", a.inputs, "Frame files or directories of frames")->required();
  v->add_option("--bayer", a.bayer,
                "Bayer phase (RGGB, GRBG, GBRG, BGGR); default: from the file, else RGGB");
  auto* size = v->add_option("--size", a.size, "Expected frame size WIDTHxHEIGHT");
  size->capture_default_str();
  v->add_option("--camera", a.camera,
                "camera_info YAML: its focal length and image size (default: f = 600 px)");
  v->add_option("--pattern", a.pattern,
                "Marker pattern YAML: its balls and triangle (default: the paper's)");
  v->add_option("--lut", a.lut,
                "Colour LUT (lut.bin from calibrate-color); default: the built-in colour model");
  v->add_option("--subpixel", a.subpixel, "Sub-pixel centre method: chords or centroid")
      ->capture_default_str();
  v->add_flag("--track", a.track, "Tracking mode: search near the previous frame's markers first");
  v->add_flag("--json", a.json, "One JSON object per line");
  v->add_option("--annotate", a.annotate,
                "Write DIR/<frame>.png: upright colour view with markers, L/M/R, rejected regions");
  v->add_option("--white-balance", a.white_balance,
                "For --annotate: grey-world (default), raw, or R,G,B gains");
  v->add_option("--mount", a.mount, "Camera mount YAML for --annotate's upright view and labels");
  v->add_flag("--report", a.report,
              "Per frame and in total: claims and, against FRAME.json beside a frame, the "
              "detection rate and false claims");
  v->callback([&ctx, size] {
    imageio::FrameOptions fo;
    parse_size(a.size, "--size", &fo.width, &fo.height);
    fo.bayer = parse_bayer_option(a.bayer);
    const vision::ColorLut lut = load_color_lut(a.lut);
    vision::DetectorConfig cfg;
    cfg.subpixel = parse_subpixel_option(a.subpixel);
    cfg = detector_options(a.camera, a.pattern, cfg, size->count() > 0, &fo);
    vision::Detector det(fo.width, fo.height, lut, cfg);
    vision::Detection prev;
    DetectionReport report;
    geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
    if (!a.mount.empty()) mount = load_yaml_file(a.mount, geometry::parse_mount_yaml);
    const FrameAnnotator annotator(a.annotate, a.white_balance, mount, lut);
    const FrameLoopCounts counts = for_each_frame(
        a.inputs, fo, "detect", a.json,
        [&](const std::string& path, const imageio::Frame& frame, double) {
          const auto t0 = std::chrono::steady_clock::now();
          const vision::Detection& d =
              a.track ? det.track(frame.view(), prev) : det.detect(frame.view());
          const auto t1 = std::chrono::steady_clock::now();
          const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
          prev = d;
          const TruthVerdict verdict = a.report ? report.add(path, d) : TruthVerdict::NoTruth;
          if (annotator.enabled()) {
            std::string line = path + ": " + vision::to_string(d.status) + ", " +
                               std::to_string(d.count) + " markers";
            if (a.report) line += ", truth: " + std::string(to_string(verdict));
            annotator.write(path, frame, d, {line, "magenta: marker-coloured regions not chosen"});
          }
          if (a.json) {
            nlohmann::json j = detection_json(d);
            if (a.report) j["truth"] = to_string(verdict);
            j["file"] = path;
            j["format"] = vision::to_string(frame.format);
            j["time_ms"] = ms;
            std::cout << j.dump() << "\n";
          } else {
            std::cout << path << ": " << vision::to_string(d.status) << ", " << d.count
                      << " markers";
            for (int i = 0; i < d.count; ++i) {
              const auto& m = d.markers[size_t(i)];
              std::cout << std::fixed << std::setprecision(2) << " (" << m.x_px << ", " << m.y_px
                        << " r " << m.radius_px << ")";
            }
            std::cout << std::setprecision(3) << ", " << ms << " ms";
            if (a.report) std::cout << ", truth: " << to_string(verdict);
            std::cout << "\n";
          }
        });
    if (a.report) {
      if (a.json) {
        std::cout << nlohmann::json{{"report", report.summary_json()}}.dump() << "\n";
      } else {
        std::cout << report.summary() << "\n";
      }
    }
    report_failed_inputs(counts, "detect", ctx);
  });
}

}  // namespace tandem::cli
