// tandem calibrate-color: a colour LUT (lut.bin) from frames whose balls are labelled
// (a JSON file beside the frame, as `tandem render` writes) or found automatically by the
// detector with the built-in colour model.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

#include "frame_inputs.hpp"
#include "tandem/imageio/frame_file.hpp"
#include "tandem/vision/color_calibration.hpp"
#include "tandem/vision/detector.hpp"
#include "tandem/vision/white_balance.hpp"
#include "tandem/vision/yuv.hpp"
#include "truth_labels.hpp"
#include "verbs.hpp"
#include "vision_options.hpp"

namespace tandem::cli {

namespace {
struct CalibArgs {
  std::vector<std::string> inputs;
  std::string out, bayer, size = "640x480", labels = "any", seed_lut, camera, pattern;
  bool size_given = false;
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

imageio::FrameOptions frame_options(const CalibArgs& a) {
  imageio::FrameOptions fo;
  parse_size(a.size, "--size", &fo.width, &fo.height);
  if (!a.bayer.empty()) {
    vision::PixelFormat f;
    if (!vision::parse_pixel_format(a.bayer, &f) || !vision::is_bayer(f)) {
      throw Failure("--bayer: unknown Bayer phase '" + a.bayer + "'");
    }
    fo.bayer = f;
  }
  return fo;
}

// The LUT the detector labels frames with: --detect-lut, else the colour model's.
vision::ColorLut detection_lut(const CalibArgs& a, const vision::ColorLut& model_lut) {
  if (a.seed_lut.empty()) return model_lut;
  const auto bytes = read_binary_file(a.seed_lut);
  try {
    return vision::decode_lut(bytes.data(), bytes.size(), a.seed_lut);
  } catch (const std::runtime_error& e) {
    throw Failure(e.what());
  }
}

// The balls of one frame: from FRAME.json, or found by the detector (`*source` says which).
std::vector<Ball> frame_balls(const CalibArgs& a, const std::string& path,
                              const imageio::Frame& frame, vision::Detector& det,
                              std::string* source) {
  const std::string lj = json_beside(path);
  const bool have_json = std::ifstream(lj).good();
  *source = "json";
  if (a.labels == "json" || (a.labels == "any" && have_json)) return read_labels(lj);
  *source = "auto";
  std::vector<Ball> balls;
  const vision::Detection& d = det.detect(frame.view());
  if (d.status == vision::DetectionStatus::Ok) {
    for (int i = 0; i < d.count; ++i) {
      const auto& m = d.markers[size_t(i)];
      balls.push_back({m.x_px, m.y_px, m.radius_px, true});
    }
  }
  return balls;
}

// The RGB of cell (qx, qy) as the detector sees it: a Bayer quad (R, (G1+G2)/2, B) or a
// 2x2 YUYV block converted.
vision::Rgb cell_rgb(const imageio::Frame& frame, int qx, int qy) {
  const vision::ImageView view = frame.view();
  if (vision::is_bayer(frame.format)) {
    int sum[3] = {0, 0, 0};
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        sum[vision::bayer_channel(frame.format, dx, dy)] +=
            view.data[size_t(2 * qy + dy) * size_t(view.stride) + size_t(2 * qx + dx)];
      }
    }
    return {double(sum[0]), double(sum[1] / 2), double(sum[2])};
  }
  const uint8_t* c = view.data + size_t(2 * qy) * size_t(view.stride) + size_t(4 * qx);
  const uint8_t* d = c + view.stride;
  const vision::Rgb rgb = vision::yuv_to_rgb(
      {(c[0] + c[2] + d[0] + d[2]) / 4.0, (c[1] + d[1]) / 2.0, (c[3] + d[3]) / 2.0});
  auto q = [](double x) { return double(std::lround(std::clamp(x, 0.0, 255.0))); };
  return {q(rgb.r), q(rgb.g), q(rgb.b)};
}

// One sample per 2x2 cell: positive well inside a ball, negative well outside every
// ball, none in the ring between.
void add_samples(const CalibArgs& a, const imageio::Frame& frame, const std::vector<Ball>& balls,
                 vision::ColorHistogram* hist) {
  const int cw = frame.width / 2, ch = frame.height / 2;
  // The LUT is indexed as the detector sees a cell: after its grey-world white balance
  // (identity for YUYV, and for a frame too dark to tell, as on the detector's first frame).
  const vision::WhiteBalanceGains wb =
      vision::grey_world_gains(frame.view(), vision::WhiteBalanceConfig{})
          .value_or(vision::WhiteBalanceGains{});
  const auto r_scale = vision::scaled_values(wb.r), b_scale = vision::scaled_values(wb.b);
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
      const vision::Rgb rgb = cell_rgb(frame, qx, qy);
      hist->add(r_scale[size_t(rgb.r)], int(rgb.g), b_scale[size_t(rgb.b)], pos);
    }
  }
}

struct Tally {
  int used = 0, failed = 0, unlabelled = 0;
};

// Every input frame's samples into `hist`; unusable inputs are reported and counted.
Tally sample_frames(const CalibArgs& a, const imageio::FrameOptions& fo, vision::Detector& det,
                    vision::ColorHistogram* hist) {
  Tally t;
  for (const auto& in : expand_frame_inputs(a.inputs)) {
    std::vector<Ball> balls;
    imageio::Frame frame;
    std::string source = "json";
    try {
      if (!in.error.empty()) throw std::runtime_error(in.error);
      frame = imageio::load_frame(in.path, fo);
      balls = frame_balls(a, in.path, frame, det, &source);
    } catch (const std::exception& e) {
      ++t.failed;
      std::cerr << "tandem calibrate-color: " << e.what() << "\n";
      continue;
    }
    if (std::none_of(balls.begin(), balls.end(), [](const Ball& b) { return b.positive; })) {
      ++t.unlabelled;
      std::cerr << "tandem calibrate-color: " << in.path << ": no balls (" << source
                << " labels), frame skipped\n";
      continue;
    }
    ++t.used;
    add_samples(a, frame, balls, hist);
  }
  return t;
}

void calibrate(const CalibArgs& a, Context& ctx) {
  if (a.labels != "json" && a.labels != "auto" && a.labels != "any") {
    throw Failure("--labels: expected json, auto or any, got '" + a.labels + "'");
  }
  imageio::FrameOptions fo = frame_options(a);
  // The automatic labels come from the detector the follower runs with this camera and marker.
  const vision::DetectorConfig cfg = detector_options(a.camera, a.pattern, {}, a.size_given, &fo);
  const vision::ColorLut model_lut = vision::ColorLut::from_model(vision::ColorModel{});
  vision::Detector det(fo.width, fo.height, detection_lut(a, model_lut), cfg);
  vision::ColorHistogram hist;
  const Tally t = sample_frames(a, fo, det, &hist);
  if (t.used == 0) throw Failure("no usable frames: nothing to calibrate from");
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
            << " bins marked, from " << t.used << " frames (" << hist.positives << " positive, "
            << hist.negatives << " negative cell samples); " << rep.accepted_bins
            << " bins from samples, " << rep.grown_bins << " grown, " << rep.rejected_bins
            << " rejected; covers " << 100.0 * rep.positive_coverage << " % of positives, "
            << 100.0 * rep.negative_leak << " % of negatives\n";
  if (t.unlabelled > 0) {
    std::cerr << "tandem calibrate-color: " << t.unlabelled
              << " frames without balls were skipped\n";
  }
  if (t.failed > 0) {
    std::cerr << "tandem calibrate-color: " << t.failed << " inputs could not be used\n";
    ctx.exit_code = Exit::Failed;
  }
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
  auto* size = v->add_option("--size", a.size, "Expected frame size WIDTHxHEIGHT");
  size->capture_default_str();
  v->add_option("--camera", a.camera,
                "camera_info YAML for --labels auto: its focal length and image size");
  v->add_option("--pattern", a.pattern,
                "Marker pattern YAML for --labels auto (default: the paper's triangle)");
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
  v->callback([&ctx, size] {
    a.size_given = size->count() > 0;
    calibrate(a, ctx);
  });
}

}  // namespace tandem::cli
