// tandem calibrate-color: a colour LUT (lut.bin) from frames whose balls are labelled
// (a JSON file beside the frame, as `tandem render` writes) or found automatically by the
// detector with the built-in colour model.
#include <cmath>
#include <fstream>
#include <iostream>

#include "frame_inputs.hpp"
#include "tandem/imageio/frame_file.hpp"
#include "tandem/vision/color_calibration.hpp"
#include "tandem/vision/detector.hpp"
#include "tandem/vision/yuv.hpp"
#include "truth_labels.hpp"
#include "verbs.hpp"

namespace tandem::cli {

namespace {
struct CalibArgs {
  std::vector<std::string> inputs;
  std::string out, bayer, size = "640x480", labels = "any", seed_lut;
  double inner = 0.7, outer = 1.6;
  vision::CalibrationOptions opt;
  bool union_model = false;
};

struct Ball {
  double x, y, r;
  bool positive;
};

std::vector<Ball> read_labels(const std::string& path) {
  std::vector<Ball> out;
  for (const LabelledBall& b : read_ball_labels(path))
    out.push_back({b.x_px, b.y_px, b.radius_px, b.visible});
  return out;
}
}  // namespace

void add_calibrate_color(CLI::App& app, Context& ctx) {
  static CalibArgs a;
  auto* v = app.add_subcommand(
      "calibrate-color",
      "Build a colour LUT (lut.bin) from frames with labelled or detected balls");
  v->add_option("IMAGES", a.inputs, "Frame files or directories (PGM, PNG, YUYV)")->required();
  v->add_option("--out", a.out, "Output lut.bin")->required();
  v->add_option("--labels", a.labels,
                "Where the balls come from: json (FRAME.json beside each frame), auto (the "
                "detector), any (json if present, else auto)")
      ->capture_default_str();
  v->add_option("--bayer", a.bayer, "Bayer phase; default: from the file, else RGGB");
  v->add_option("--size", a.size, "Expected frame size WIDTHxHEIGHT")->capture_default_str();
  v->add_option("--detect-lut", a.seed_lut,
                "LUT for automatic labelling (default: the colour model)");
  v->add_option("--inner", a.inner, "Positive samples within this fraction of a ball's radius")
      ->capture_default_str();
  v->add_option("--outer", a.outer, "Negative samples beyond this multiple of every radius (+3 px)")
      ->capture_default_str();
  v->add_option("--min-positive", a.opt.min_positive, "Samples a bin needs")->capture_default_str();
  v->add_option("--min-likelihood-ratio", a.opt.min_likelihood_ratio,
                "Accept a bin whose share of positives is this many times its share of negatives")
      ->capture_default_str();
  v->add_option("--grow", a.opt.grow_steps, "Grow into negative-free neighbour bins, steps")
      ->capture_default_str();
  v->add_flag("--union-model", a.union_model, "Also keep every bin of the built-in colour model");
  v->callback([&ctx] {
    if (a.labels != "json" && a.labels != "auto" && a.labels != "any") {
      throw Failure("--labels: expected json, auto or any, got '" + a.labels + "'");
    }
    imageio::FrameOptions fo;
    parse_size(a.size, "--size", &fo.width, &fo.height);
    if (!a.bayer.empty()) {
      vision::PixelFormat f;
      if (!vision::parse_pixel_format(a.bayer, &f) || !vision::is_bayer(f)) {
        throw Failure("--bayer: unknown Bayer phase '" + a.bayer + "'");
      }
      fo.bayer = f;
    }
    const vision::ColorLut model_lut = vision::ColorLut::from_model(vision::ColorModel{});
    vision::ColorLut detect_lut = model_lut;
    if (!a.seed_lut.empty()) {
      const auto bytes = read_binary_file(a.seed_lut);
      try {
        detect_lut = vision::decode_lut(bytes.data(), bytes.size(), a.seed_lut);
      } catch (const std::runtime_error& e) {
        throw Failure(e.what());
      }
    }
    vision::Detector det(fo.width, fo.height, detect_lut);
    vision::ColorHistogram hist;
    int used = 0, failed = 0, unlabelled = 0;
    for (const auto& in : expand_frame_inputs(a.inputs)) {
      std::string error = in.error;
      std::vector<Ball> balls;
      imageio::Frame frame;
      std::string source = "json";
      try {
        if (!error.empty()) throw std::runtime_error(error);
        frame = imageio::load_frame(in.path, fo);
        const std::string lj = json_beside(in.path);
        const bool have_json = std::ifstream(lj).good();
        if (a.labels == "json" || (a.labels == "any" && have_json)) {
          balls = read_labels(lj);
        } else {
          source = "auto";
          const vision::Detection& d = det.detect(frame.view());
          if (d.status == vision::DetectionStatus::ok) {
            for (int i = 0; i < d.count; ++i) {
              const auto& m = d.markers[size_t(i)];
              balls.push_back({m.x_px, m.y_px, m.radius_px, true});
            }
          }
        }
      } catch (const std::exception& e) {
        ++failed;
        std::cerr << "tandem calibrate-color: " << e.what() << "\n";
        continue;
      }
      int positives = 0;
      for (const auto& b : balls)
        positives += b.positive ? 1 : 0;
      if (positives == 0) {
        ++unlabelled;
        std::cerr << "tandem calibrate-color: " << in.path << ": no balls (" << source
                  << " labels), frame skipped\n";
        continue;
      }
      ++used;
      // One sample per 2x2 cell, as the detector sees it.
      const int cw = frame.width / 2, ch = frame.height / 2;
      const vision::ImageView view = frame.view();
      for (int qy = 0; qy < ch; ++qy) {
        for (int qx = 0; qx < cw; ++qx) {
          const double px = 2 * qx + 0.5, py = 2 * qy + 0.5;
          bool pos = false, neutral = false;
          for (const auto& b : balls) {
            const double d = std::hypot(px - b.x, py - b.y);
            if (b.positive && d <= a.inner * b.r - 1.0) pos = true;
            if (d < a.outer * b.r + 3.0) neutral = true;
          }
          if (!pos && neutral) continue;
          int r, g, bl;
          if (vision::is_bayer(frame.format)) {
            int sum[3] = {0, 0, 0};
            for (int dy = 0; dy < 2; ++dy) {
              for (int dx = 0; dx < 2; ++dx) {
                sum[vision::bayer_channel(frame.format, dx, dy)] +=
                    view.data[size_t(2 * qy + dy) * size_t(view.stride) + size_t(2 * qx + dx)];
              }
            }
            r = sum[0];
            g = sum[1] / 2;
            bl = sum[2];
          } else {
            const uint8_t* c = view.data + size_t(2 * qy) * size_t(view.stride) + size_t(4 * qx);
            const uint8_t* d = c + view.stride;
            const vision::Rgb rgb = vision::yuv_to_rgb(
                {(c[0] + c[2] + d[0] + d[2]) / 4.0, (c[1] + d[1]) / 2.0, (c[3] + d[3]) / 2.0});
            auto q = [](double x) { return int(std::lround(std::clamp(x, 0.0, 255.0))); };
            r = q(rgb.r);
            g = q(rgb.g);
            bl = q(rgb.b);
          }
          hist.add(r, g, bl, pos);
        }
      }
    }
    if (used == 0) throw Failure("no usable frames: nothing to calibrate from");
    vision::CalibrationReport rep;
    vision::ColorLut lut = vision::lut_from_histogram(hist, a.opt, &rep);
    if (a.union_model) {
      for (int i = 0; i < vision::ColorLut::kSize; ++i)
        if (model_lut[i] == vision::ColorLut::kMarker) lut.set(i, true);
    }
    const std::vector<uint8_t> bytes = vision::encode_lut(lut);
    std::ofstream out(a.out, std::ios::binary);
    if (!out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()))) {
      throw Failure(a.out + ": cannot write");
    }
    std::cout << a.out << ": " << lut.count() << " of " << vision::ColorLut::kSize
              << " bins marked, from " << used << " frames (" << hist.positives << " positive, "
              << hist.negatives << " negative cell samples); " << rep.accepted_bins
              << " bins from samples, " << rep.grown_bins << " grown, " << rep.rejected_bins
              << " rejected; covers " << 100.0 * rep.positive_coverage << " % of positives, "
              << 100.0 * rep.negative_leak << " % of negatives\n";
    if (unlabelled > 0) {
      std::cerr << "tandem calibrate-color: " << unlabelled
                << " frames without balls were skipped\n";
    }
    if (failed > 0) {
      std::cerr << "tandem calibrate-color: " << failed << " inputs could not be used\n";
      ctx.exit_code = 1;
    }
  });
}

}  // namespace tandem::cli
