// tandem detect: the ball-marker detector over frames and directories of frames, one
// process, frames streamed; one line (JSON with --json) per frame.
#include <chrono>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "frame_inputs.hpp"
#include "tandem/imageio/frame_file.hpp"
#include "tandem/vision/detector.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {
struct DetectArgs {
  std::vector<std::string> inputs;
  std::string bayer, size = "640x480", lut, subpixel = "chords";
  bool json = false, track = false;
};

nlohmann::json detection_json(const vision::Detection& d) {
  nlohmann::json markers = nlohmann::json::array();
  for (int i = 0; i < d.count; ++i) {
    const auto& m = d.markers[size_t(i)];
    markers.push_back({{"x_px", m.x_px},
                       {"y_px", m.y_px},
                       {"bbox_x_px", m.bbox_x_px},
                       {"bbox_y_px", m.bbox_y_px},
                       {"radius_px", m.radius_px},
                       {"roundness", m.roundness},
                       {"votes", m.votes},
                       {"area_px", m.area_px},
                       {"bbox_px", {m.x0_px, m.y0_px, m.x1_px, m.y1_px}}});
  }
  const auto& c = d.counters;
  return {{"status", vision::to_string(d.status)},
          {"count", d.count},
          {"markers", markers},
          {"tracked", d.tracked},
          {"full_scan", d.full_scan},
          {"counters",
           {{"probes", c.probes},
            {"cells_classified", c.cells_classified},
            {"regions", c.regions},
            {"rejected_border", c.rejected_border},
            {"rejected_size", c.rejected_size},
            {"rejected_aspect", c.rejected_aspect},
            {"rejected_fill", c.rejected_fill},
            {"rejected_contrast", c.rejected_contrast},
            {"rejected_roundness", c.rejected_roundness},
            {"round_regions", c.round_regions},
            {"region_overflow", c.region_overflow}}}};
}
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
    if (!a.bayer.empty()) {
      vision::PixelFormat f;
      if (!vision::parse_pixel_format(a.bayer, &f) || !vision::is_bayer(f)) {
        throw Failure("--bayer: unknown Bayer phase '" + a.bayer + "' (RGGB, GRBG, GBRG, BGGR)");
      }
      fo.bayer = f;
    }
    vision::ColorLut lut = vision::ColorLut::from_model(vision::ColorModel{});
    if (!a.lut.empty()) {
      const std::vector<uint8_t> bytes = read_binary_file(a.lut);
      try {
        lut = vision::decode_lut(bytes.data(), bytes.size(), a.lut);
      } catch (const std::runtime_error& e) {
        throw Failure(e.what());
      }
    }
    vision::DetectorConfig cfg;
    if (a.subpixel == "centroid") {
      cfg.subpixel = vision::SubpixelMethod::centroid;
    } else if (a.subpixel != "chords") {
      throw Failure("--subpixel: expected chords or centroid, got '" + a.subpixel + "'");
    }
    vision::Detector det(fo.width, fo.height, lut, cfg);
    vision::Detection prev;
    int failed = 0, frames = 0;
    for (const auto& in : expand_frame_inputs(a.inputs)) {
      std::string error = in.error;
      imageio::Frame frame;
      if (error.empty()) {
        try {
          frame = imageio::load_frame(in.path, fo);
        } catch (const imageio::ImageError& e) {
          error = e.what();
        }
      }
      if (!error.empty()) {
        ++failed;
        std::cerr << "tandem detect: " << error << "\n";
        if (a.json) std::cout << nlohmann::json{{"file", in.path}, {"error", error}}.dump() << "\n";
        continue;
      }
      ++frames;
      const auto t0 = std::chrono::steady_clock::now();
      const vision::Detection& d =
          a.track ? det.track(frame.view(), prev) : det.detect(frame.view());
      const auto t1 = std::chrono::steady_clock::now();
      const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      prev = d;
      if (a.json) {
        nlohmann::json j = detection_json(d);
        j["file"] = in.path;
        j["format"] = vision::to_string(frame.format);
        j["time_ms"] = ms;
        std::cout << j.dump() << "\n";
      } else {
        std::cout << in.path << ": " << vision::to_string(d.status) << ", " << d.count
                  << " markers";
        for (int i = 0; i < d.count; ++i) {
          const auto& m = d.markers[size_t(i)];
          std::cout << std::fixed << std::setprecision(2) << " (" << m.x_px << ", " << m.y_px
                    << " r " << m.radius_px << ")";
        }
        std::cout << std::setprecision(3) << ", " << ms << " ms\n";
      }
      std::cout.flush();
    }
    if (failed > 0) {
      std::cerr << "tandem detect: " << failed << " of " << (failed + frames)
                << " inputs could not be processed\n";
      ctx.exit_code = 1;
    }
  });
}

}  // namespace tandem::cli
