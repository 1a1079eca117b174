// bench_vision: the detector's accuracy over 10 000 rendered frames, its speed (full scan,
// tracking, and an OpenCV reference pipeline on the same frames) and its instruction
// count under callgrind.
//
//   bench_vision [--frames N] [--timing-frames M] [--no-callgrind] [--print-markers]
//                [--save-frames FILE]   (keep part 4's frames, for a callgrind run by hand)
//   bench_vision --callgrind-child MODE FILE   (run by the bench itself under valgrind)
//
// Frames are rendered by tandem_render with fixed seeds; every figure is measured in this
// run. Timings per frame: "cold" is one call with the frame evicted from the caches (as
// fresh from the camera's DMA; the method's own tables and buffers warm from a call on the
// previous frame, as in a running loop); "warm" the fastest of three calls in a row (the machine is
// shared). Median and p99 over frames. The memory bound rows time only the fetch of the frame's
// cache lines; "first call, cached" is one call on a frame fetched just before, which splits
// the cold time into warm + first sight of the frame + memory (printed after the ratios).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "scoring.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"
#include "tandem/test/bench.hpp"
#include "tandem/vision/detector.hpp"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define TANDEM_HAVE_CALLGRIND 1
#endif

#ifdef TANDEM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

using namespace tandem;
using Clock = test::BenchClock;
using test::best_of_3_us;
using test::cold_us;
using test::quantiles;
using test::Quantiles;
using vision_scoring::ErrorStats;

namespace {

constexpr int kW = 640, kH = 480;

vision::ImageView bayer_view(const std::vector<uint8_t>& f) {
  return {f.data(), kW, kH, kW, vision::PixelFormat::BayerRggb};
}

// The memory lower bound of a cold frame: one byte of each 64-byte line of pixel rows
// y = 0, every, 2 every, ... and the `rows - 1` rows after each (all rows: every = rows = 1;
// the probe rows: every = 4, rows = 2), in address order, as independent loads: no work,
// only the fetch, with the best pattern for the hardware prefetcher on this machine.
volatile uint32_t fetch_sink = 0;
void fetch_lines(const std::vector<uint8_t>& f, int every, int rows) {
  uint32_t sum = 0;
  for (int y = 0; y < kH; y += every) {
    const uint8_t* p = f.data() + size_t(y) * kW;
    for (int b = 0; b < rows * kW; b += 64)
      sum += p[b];
  }
  fetch_sink = fetch_sink + sum;
}

// --print-markers: every detection of parts 1-3 in full precision, one line each, so two
// builds' outputs can be compared byte for byte (a speed change must not move a result).
bool print_markers = false;
void print_detection(const char* part, size_t i, const vision::Detection& d) {
  if (!print_markers) return;
  std::printf("%s %zu %s %d %d %.9g %.9g", part, i, vision::to_string(d.status), d.count,
              int(d.rebalanced), double(d.gain_r), double(d.gain_b));
  for (int k = 0; k < d.count; ++k) {
    const vision::Marker& m = d.markers[size_t(k)];
    std::printf(" | %.9g %.9g %.9g %.9g %.9g %d", double(m.x_px), double(m.y_px),
                double(m.radius_px), double(m.roundness), double(m.votes), m.area_px);
  }
  std::printf("\n");
}

// The grey-world estimate alone (vision::grey_world_gains over the whole frame).
volatile float grey_sink = 0;
void grey_world(const std::vector<uint8_t>& f) {
  const auto g = vision::grey_world_gains(bayer_view(f), vision::WhiteBalanceConfig{});
  grey_sink = grey_sink + (g ? g->r : 0.0f);
}

#ifdef TANDEM_HAVE_OPENCV
// The reference pipeline doing the same job with OpenCV: demosaic, HSV, the same colour
// box (vision::ColorModel), external contours, minimum enclosing circles; keep the three
// largest blobs that are round enough (area / circle area >= 0.6) and within the size
// limits. Returns the number of markers found (centres in *cx, *cy).
struct OpenCvPipeline {
  cv::Mat bgr, hsv, mask;
  std::vector<std::vector<cv::Point>> contours;
  vision::ColorModel model;
  int run(const std::vector<uint8_t>& frame, float* cx, float* cy) {
    const cv::Mat raw(kH, kW, CV_8UC1, const_cast<uint8_t*>(frame.data()));
    cv::cvtColor(raw, bgr, cv::COLOR_BayerBG2BGR);  // OpenCV names RGGB "BayerBG"
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);      // H in [0, 180)
    cv::inRange(hsv, cv::Scalar(model.hue_min_deg / 2, model.min_saturation * 255, model.min_value),
                cv::Scalar(model.hue_max_deg / 2, 255, model.max_value), mask);
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    struct Blob {
      double area;
      cv::Point2f c;
    };
    Blob best[4];
    int n = 0;
    for (const auto& c : contours) {
      const double area = cv::contourArea(c);
      if (area < 8) continue;
      const cv::Rect bb = cv::boundingRect(c);
      if (std::max(bb.width, bb.height) > 100 || bb.x == 0 || bb.y == 0 || bb.br().x >= kW ||
          bb.br().y >= kH)
        continue;
      cv::Point2f centre;
      float r;
      cv::minEnclosingCircle(c, centre, r);
      if (area < 0.6 * M_PI * r * r * 0.8) continue;  // lattice contours: a little slack
      Blob b{area, centre};
      int i = std::min(n, 3);
      while (i > 0 && best[i - 1].area < b.area) {
        if (i < 4) best[i] = best[i - 1];
        --i;
      }
      if (i < 4) best[i] = b;
      n = std::min(n + 1, 4);
    }
    const int k = std::min(n, 3);
    for (int i = 0; i < k; ++i) {
      cx[i] = best[i].c.x;
      cy[i] = best[i].c.y;
    }
    return k;
  }
};
#endif

// ---- callgrind --------------------------------------------------------------------------

// Child: read frames from FILE, run the detector on each with collection on only inside
// the call, dump the counters after every frame.
int callgrind_child(const std::string& mode, const std::string& file) {
#ifdef TANDEM_HAVE_CALLGRIND
  const std::vector<std::vector<uint8_t>> frames = test::read_frames(file, size_t(kW) * kH);
  vision::Detector det(kW, kH, vision::ColorLut::from_model(vision::ColorModel{}));
  vision::Detection prev = det.detect(bayer_view(frames[0]));
  int found = 0;
  for (size_t i = 1; i < frames.size(); ++i) {
    CALLGRIND_ZERO_STATS;
    CALLGRIND_TOGGLE_COLLECT;
    const vision::Detection& d = mode == "track" ? det.track(bayer_view(frames[i]), prev)
                                                 : det.detect(bayer_view(frames[i]));
    CALLGRIND_TOGGLE_COLLECT;
    CALLGRIND_DUMP_STATS;
    found += d.count;
    prev = d;
  }
  std::printf("%d\n", found);
  return 0;
#else
  (void)mode;
  (void)file;
  return 2;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  int n_frames = 10000, n_timing = 1000;
  bool callgrind = true;
  std::string save_frames;  // part 4's frames are kept there (and written even without callgrind)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--callgrind-child" && i + 2 < argc) return callgrind_child(argv[i + 1], argv[i + 2]);
    if (a == "--frames" && i + 1 < argc) {
      n_frames = std::max(10, std::atoi(argv[++i]));
    } else if (a == "--timing-frames" && i + 1 < argc) {
      n_timing = std::max(10, std::atoi(argv[++i]));
    } else if (a == "--no-callgrind") {
      callgrind = false;
    } else if (a == "--print-markers") {
      print_markers = true;
    } else if (a == "--save-frames" && i + 1 < argc) {
      save_frames = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: bench_vision [--frames N] [--timing-frames M] [--no-callgrind] "
                   "[--print-markers] [--save-frames FILE]\n");
      return 2;
    }
  }
  render::Renderer renderer;
  const vision::ColorLut lut = vision::ColorLut::from_model(vision::ColorModel{});
  vision::Detector full(kW, kH, lut), trk(kW, kH, lut);
  vision::DetectorConfig plain_cfg;  // the same without the per-frame white balance
  plain_cfg.white_balance.enabled = false;
  vision::Detector plain(kW, kH, lut, plain_cfg);
  // The defaults before the scenario grid (no grow box, RHT inliers 0.75): timed on the
  // same frames, so the cost of the new defaults is measured in this run.
  vision::ColorModel before_model;
  before_model.grow_hue_margin_deg = 0;
  before_model.grow_min_saturation = before_model.min_saturation;
  before_model.grow_min_value = before_model.min_value;
  vision::DetectorConfig before_cfg;
  before_cfg.rht = vision::RhtConfig{};
  vision::Detector before(kW, kH, vision::ColorLut::from_model(before_model), before_cfg);
  std::vector<uint8_t> frame(size_t(kW) * kH);
  std::printf(
      "bench_vision: reference camera (f = 600 px, k1 = -0.36), 640x480 RGGB, read noise 0.5 DN,\n"
      "optical blur sigma 1-2 px, exposure 3-8 ms, small relative motion, 8 clutter objects\n\n");

  // ---- 1. Accuracy: independent frames, 0.5-3.0 m ---------------------------------------
  constexpr int kBins = 5;
  struct Bin {
    int frames = 0, detected = 0, ambiguous = 0;
    ErrorStats sub, bbox, sub_x, sub_y, bbox_x, bbox_y, centre;
  } bins[kBins], all;
  std::vector<double> t_full_acc;
  const auto t_start = Clock::now();
  for (int i = 0; i < n_frames; ++i) {
    const int b = i % kBins;
    render::HoverOptions o;
    o.distance_m = 0.5 + 0.5 * b + 0.5 * ((i / kBins) + 0.5) / ((n_frames + kBins - 1) / kBins);
    const render::Scene s = render::hover_scene(1000000 + uint64_t(i), o);
    const render::GroundTruth t = renderer.render(s, frame.data(), frame.size());
    const auto t0 = Clock::now();
    const vision::Detection& d = full.detect(bayer_view(frame));
    t_full_acc.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    print_detection("accuracy", size_t(i), d);
    const auto sc = vision_scoring::score(d, t);
    for (Bin* bn : {&bins[b], &all}) {
      ++bn->frames;
      if (!sc.detected) continue;
      ++bn->detected;
      bn->ambiguous += d.status == vision::DetectionStatus::Ambiguous;
      for (int k = 0; k < 3; ++k) {
        const auto& m = d.markers[size_t(k)];
        bn->sub.add(sc.sub_px[k]);
        bn->bbox.add(sc.bbox_px[k]);
        bn->sub_x.add(std::fabs(sc.sub_dx[k]));
        bn->sub_y.add(std::fabs(sc.sub_dy[k]));
        // bbox error per axis, from the same truth
        const double ex = m.bbox_x_px - (m.x_px - sc.sub_dx[k]),
                     ey = m.bbox_y_px - (m.y_px - sc.sub_dy[k]);
        bn->bbox_x.add(std::fabs(ex));
        bn->bbox_y.add(std::fabs(ey));
        bn->centre.add(sc.sub_vs_centre_px[k]);
      }
    }
  }
  std::printf("1. Detection on %d frames with the pattern (%.0f s)\n", n_frames,
              std::chrono::duration<double>(Clock::now() - t_start).count());
  std::printf(
      "| distance | frames | detected | rate | ambiguous | sub-px RMS (x / y) | sub-px max | bbox "
      "RMS (x / y) | bbox max | sub-px vs sphere centre RMS |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  auto row = [](const char* name, const Bin& b) {
    std::printf(
        "| %s | %d | %d | %.2f %% | %d | %.3f (%.3f / %.3f) | %.2f | %.3f (%.3f / %.3f) | %.2f | "
        "%.3f |\n",
        name, b.frames, b.detected, 100.0 * b.detected / std::max(1, b.frames), b.ambiguous,
        b.sub.rms(), b.sub_x.rms(), b.sub_y.rms(), b.sub.max, b.bbox.rms(), b.bbox_x.rms(),
        b.bbox_y.rms(), b.bbox.max, b.centre.rms());
  };
  for (int b = 0; b < kBins; ++b) {
    char name[32];
    std::snprintf(name, sizeof name, "%.1f-%.1f m", 0.5 + 0.5 * b, 1.0 + 0.5 * b);
    row(name, bins[b]);
  }
  row("all", all);

  int claimed = 0, any_region = 0;
  for (int i = 0; i < n_frames; ++i) {
    render::HoverOptions o;
    o.pattern = false;
    o.distance_m = 0.5 + 2.5 * (i + 0.5) / n_frames;
    const render::Scene s = render::hover_scene(2000000 + uint64_t(i), o);
    const render::GroundTruth t = renderer.render(s, frame.data(), frame.size());
    const vision::Detection& d = full.detect(bayer_view(frame));
    print_detection("pattern-free", size_t(i), d);
    claimed += vision_scoring::score(d, t).claimed;
    any_region += d.count > 0;
  }
  std::printf(
      "\n2. False positives on %d frames with clutter and the leader but no pattern:\n"
      "   %d frames claim the marker (status ok or ambiguous): %.3f %%; %d frames have a round "
      "region\n",
      n_frames, claimed, 100.0 * claimed / n_frames, any_region);

  // ---- 3. Timing: 60 Hz hover sequences, the same frames for every method ---------------
  std::vector<double> t_full, t_track, t_cv, c_full, c_track, c_cv, t_before, c_before;
  std::vector<double> c_fetch_all, c_fetch_probe, t_fetch;       // the memory bound, same frames
  std::vector<double> c_plain, t_plain, c_grey, t_grey, f_full;  // the phases' shares
  int n_tracked = 0, our_found = 0, n_rebalanced = 0;
  const int per_seq = std::max(2, n_timing / 5);
  std::vector<std::vector<uint8_t>> callgrind_frames;
#ifdef TANDEM_HAVE_OPENCV
  cv::setNumThreads(1);
  OpenCvPipeline ocv;
  int cv_found = 0;  // frames OpenCV found three in
#endif
  // Each method runs through a whole sequence on its own, as in a running loop: its
  // tables, code and branch history are warm from the previous frame, while each frame is
  // evicted before its cold call (fresh from the camera's DMA) and then timed warm. The
  // sequence is rendered first, so no renderer state (dirty lines) is in the caches.
  using Frame = std::vector<uint8_t>;
  std::vector<Frame> frames(size_t(per_seq), Frame(frame.size()));
  auto time_method = [&](auto run, std::vector<double>& cold, std::vector<double>& warm) {
    for (const Frame& fr : frames) {
      cold.push_back(cold_us(fr, [&] { run(fr, false); }));
      warm.push_back(best_of_3_us([&] { run(fr, false); }));
      run(fr, true);  // the result, counted once
    }
  };
  // The first call on each frame with the frame cached (every line fetched first): what
  // the cold call would cost if the fetch were free. Between it and the warm time is the
  // cost of a frame not seen before (branch history), which no fetch order removes.
  auto time_first_cached = [&](auto run, std::vector<double>& out) {
    for (const Frame& fr : frames) {
      test::evict(fr);
      fetch_lines(fr, 1, 1);
      const auto t0 = Clock::now();
      run(fr);
      out.push_back(test::elapsed_us(t0));
    }
  };
  for (int q = 0; q < 5; ++q) {
    render::HoverOptions o;
    o.distance_m = 0.8 + 0.5 * q;
    const render::HoverSequence seq(300 + uint64_t(q), o);
    for (int k = 0; k < per_seq; ++k) {
      renderer.render(seq.frame(k), frames[size_t(k)].data(), frames[size_t(k)].size());
      test::evict(frames[size_t(k)]);
      if (q == 2 && k < 101) callgrind_frames.push_back(frames[size_t(k)]);
    }
    time_method(
        [&](const Frame& f, bool count) {
          const vision::Detection& d = full.detect(bayer_view(f));
          if (!count) return;
          print_detection("timing-full", c_full.size(), d);
          our_found += d.status == vision::DetectionStatus::Ok;
          n_rebalanced += d.rebalanced;
        },
        c_full, t_full);
    time_method([&](const Frame& f, bool) { plain.detect(bayer_view(f)); }, c_plain, t_plain);
    time_method([&](const Frame& f, bool) { grey_world(f); }, c_grey, t_grey);
    time_method([&](const Frame& f, bool) { fetch_lines(f, 1, 1); }, c_fetch_all, t_fetch);
    time_method([&](const Frame& f, bool) { fetch_lines(f, 4, 2); }, c_fetch_probe, t_fetch);
    time_method([&](const Frame& f, bool) { before.detect(bayer_view(f)); }, c_before, t_before);
    // Tracking: each frame's calls start from the previous frame's result.
    vision::Detection prev, start;
    time_method(
        [&](const Frame& f, bool count) {
          const vision::Detection& tr = trk.track(bayer_view(f), start);
          if (!count) return;
          print_detection("timing-track", c_track.size(), tr);
          n_tracked += tr.tracked;
          prev = tr;
          start = prev;
        },
        c_track, t_track);
#ifdef TANDEM_HAVE_OPENCV
    time_method(
        [&](const Frame& f, bool count) {
          float cx[3], cy[3];
          const int found = ocv.run(f, cx, cy);
          if (count) cv_found += found == 3;
        },
        c_cv, t_cv);
#endif
    time_first_cached([&](const Frame& f) { full.detect(bayer_view(f)); }, f_full);
  }
  const Quantiles qf = quantiles(t_full), qt = quantiles(t_track), qa = quantiles(t_full_acc);
  const Quantiles cf = quantiles(c_full), ct = quantiles(c_track);
  std::printf(
      "\n3. Time per frame, %zu frames of five 60 Hz hover sequences (0.8-2.8 m), single thread\n",
      t_full.size());
  std::printf(
      "| method | cold frame median (ms) | cold p99 (ms) | warm median (ms) | warm p99 (ms) | "
      "frames with 3 markers |\n"
      "|---|---|---|---|---|---|\n");
  std::printf("| full-frame detection | %.4f | %.4f | %.4f | %.4f | %d |\n", cf.median / 1e3,
              cf.p99 / 1e3, qf.median / 1e3, qf.p99 / 1e3, our_found);
  const Quantiles ff = quantiles(f_full);
  std::printf(
      "| full-frame detection, first call on the frame with it cached | %.4f | %.4f | | | |\n",
      ff.median / 1e3, ff.p99 / 1e3);
  const Quantiles cpl = quantiles(c_plain), qpl = quantiles(t_plain);
  std::printf("| full-frame detection, white balance off | %.4f | %.4f | %.4f | %.4f | |\n",
              cpl.median / 1e3, cpl.p99 / 1e3, qpl.median / 1e3, qpl.p99 / 1e3);
  const Quantiles cg = quantiles(c_grey), qg = quantiles(t_grey);
  std::printf(
      "| grey world alone, as a pass of its own (1 200 quads on 600 lines; not the detector's "
      "way) | %.4f | %.4f | %.4f | %.4f | |\n",
      cg.median / 1e3, cg.p99 / 1e3, qg.median / 1e3, qg.p99 / 1e3);
  const Quantiles fa = quantiles(c_fetch_all), fp = quantiles(c_fetch_probe);
  std::printf(
      "| memory bound: fetch every line of the frame (4 800), no work | %.4f | %.4f | | | |\n",
      fa.median / 1e3, fa.p99 / 1e3);
  std::printf(
      "| memory bound: fetch the probe rows' lines (2 400, two rows of four), no work | %.4f | "
      "%.4f | | | |\n",
      fp.median / 1e3, fp.p99 / 1e3);
  const Quantiles qb = quantiles(t_before), cb = quantiles(c_before);
  std::printf("| full-frame, defaults before the scenario grid | %.4f | %.4f | %.4f | %.4f | |\n",
              cb.median / 1e3, cb.p99 / 1e3, qb.median / 1e3, qb.p99 / 1e3);
  std::printf("| tracking mode (%d of %zu frames tracked) | %.4f | %.4f | %.4f | %.4f | |\n",
              n_tracked, t_track.size(), ct.median / 1e3, ct.p99 / 1e3, qt.median / 1e3,
              qt.p99 / 1e3);
#ifdef TANDEM_HAVE_OPENCV
  const Quantiles qc = quantiles(t_cv), cc = quantiles(c_cv);
  std::printf(
      "| OpenCV %s: demosaic, HSV, inRange, findContours, minEnclosingCircle | %.4f | %.4f | %.4f "
      "| %.4f | %d |\n",
      CV_VERSION, cc.median / 1e3, cc.p99 / 1e3, qc.median / 1e3, qc.p99 / 1e3, cv_found);
  std::printf(
      "speed ratio OpenCV / full-frame detection: cold median %.1fx, p99 %.1fx; warm median %.1fx, "
      "p99 %.1fx\n",
      cc.median / cf.median, cc.p99 / cf.p99, qc.median / qf.median, qc.p99 / qf.p99);
  std::printf("speed ratio OpenCV / tracking: cold median %.1fx, warm median %.1fx\n",
              cc.median / ct.median, qc.median / qt.median);
  std::printf(
      "the lowest cold median the full scan could reach, warm median + the fetch of every line: "
      "%.4f ms; the OpenCV ratio there %.1fx\n",
      (qf.median + fa.median) / 1e3, cc.median / (qf.median + fa.median));
  std::printf(
      "OpenCV cold / full-frame first call on a cached frame (no fetch at all): %.1fx\n"
      "full-frame cold median = warm %.4f + first sight of the frame %.4f + memory %.4f ms\n",
      cc.median / ff.median, qf.median / 1e3, (ff.median - qf.median) / 1e3,
      (cf.median - ff.median) / 1e3);
#else
  std::printf(
      "| OpenCV reference pipeline | not built (libopencv-dev missing: scripts/bootstrap bench) | "
      "| | | |\n");
#endif
  std::printf(
      "full-frame frames scanned twice (their white balance moved off the last gains): %d of %zu\n",
      n_rebalanced, t_full.size());
  std::printf(
      "full-frame detection on the %zu accuracy frames: median %.4f ms, p99 %.4f ms (one call "
      "each)\n",
      t_full_acc.size(), qa.median / 1e3, qa.p99 / 1e3);

  // ---- 4. Instructions per frame under callgrind ----------------------------------------
  std::printf("\n4. Instructions per frame (callgrind, %zu frames of the 1.8 m sequence)\n",
              callgrind_frames.size() - 1);
  if (!save_frames.empty()) {
    test::write_frames(save_frames, callgrind_frames, callgrind_frames.size());
    std::printf("   frames written to %s (--callgrind-child full|track %s)\n", save_frames.c_str(),
                save_frames.c_str());
  }
#ifdef TANDEM_HAVE_CALLGRIND
  if (callgrind && test::have_valgrind()) {
    const std::string file =
        (std::filesystem::temp_directory_path() / "tandem_bench_frames.raw").string();
    test::write_frames(file, callgrind_frames, callgrind_frames.size());
    for (const char* mode : {"full", "track"}) {
      const std::vector<double> per_frame = test::callgrind_per_frame("bench_vision", mode, file);
      const Quantiles s = quantiles(per_frame);
      if (!per_frame.empty()) {
        std::printf("   %-5s: mean %.0f, max %.0f instructions per frame (%zu frames)\n", mode,
                    s.mean, s.max, per_frame.size());
      } else {
        std::printf("   %-5s: callgrind run failed\n", mode);
      }
    }
    std::filesystem::remove(file);
    std::printf(
        "   reproduce: bench_vision writes the frames, then runs itself as\n"
        "   valgrind --tool=callgrind --collect-atstart=no bench_vision --callgrind-child "
        "full|track FRAMES\n"
        "   (collection is switched on only inside detect()/track(); one dump per frame)\n");
  } else {
    std::printf("   skipped (%s)\n",
                callgrind ? "valgrind not installed: scripts/bootstrap bench" : "--no-callgrind");
  }
#else
  std::printf(
      "   skipped (valgrind/callgrind.h not found at build time: scripts/bootstrap bench)\n");
#endif
  return 0;
}
