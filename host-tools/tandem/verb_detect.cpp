// tandem detect: the ball-marker detector over frames and directories of frames, one
// process, frames streamed; one line (JSON with --json) per frame.
#include <chrono>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "detection_json.hpp"
#include "frame_inputs.hpp"
#include "tandem/vision/detector.hpp"
#include "verbs.hpp"
#include "vision_options.hpp"

namespace tandem::cli {

namespace {
struct DetectArgs {
  std::vector<std::string> inputs;
  std::string bayer, size = "640x480", lut, subpixel = "chords";
  bool json = false, track = false;
};
}  // namespace

void add_detect(CLI::App& app, Context& ctx) {
  static DetectArgs a;
  auto* v = app.add_subcommand("detect", "Detect the three-ball marker in frames (PGM, PNG, YUYV)");
  v->add_option("FRAME_OR_DIR", a.inputs, "Frame files or directories of frames")->required();
  v->add_option("--bayer", a.bayer,
                "Bayer phase (RGGB, GRBG, GBRG, BGGR); default: from the file, else RGGB");
  v->add_option("--size", a.size, "Expected frame size WIDTHxHEIGHT")->capture_default_str();
  v->add_option("--lut", a.lut,
                "Colour LUT (lut.bin from calibrate-color); default: the built-in colour model");
  v->add_option("--subpixel", a.subpixel, "Sub-pixel centre method: chords or centroid")
      ->capture_default_str();
  v->add_flag("--track", a.track, "Tracking mode: search near the previous frame's markers first");
  v->add_flag("--json", a.json, "One JSON object per line");
  v->callback([&ctx] {
    imageio::FrameOptions fo;
    parse_size(a.size, "--size", &fo.width, &fo.height);
    fo.bayer = parse_bayer_option(a.bayer);
    const vision::ColorLut lut = load_color_lut(a.lut);
    vision::DetectorConfig cfg;
    cfg.subpixel = parse_subpixel_option(a.subpixel);
    vision::Detector det(fo.width, fo.height, lut, cfg);
    vision::Detection prev;
    const FrameLoopCounts counts = for_each_frame(
        a.inputs, fo, "detect", a.json,
        [&](const std::string& path, const imageio::Frame& frame, double) {
          const auto t0 = std::chrono::steady_clock::now();
          const vision::Detection& d =
              a.track ? det.track(frame.view(), prev) : det.detect(frame.view());
          const auto t1 = std::chrono::steady_clock::now();
          const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
          prev = d;
          if (a.json) {
            nlohmann::json j = detection_json(d);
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
            std::cout << std::setprecision(3) << ", " << ms << " ms\n";
          }
        });
    report_failed_inputs(counts, "detect", ctx);
  });
}

}  // namespace tandem::cli
