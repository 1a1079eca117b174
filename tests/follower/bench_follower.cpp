// bench_follower: the follower's whole per-frame path (Follower::on_frame: detector in
// tracking mode, PoseEstimator with continuity, filter, controller, supervisor; then
// command()) on rendered 640x480 RGGB frames of the paper's hover at 1.6 m, 60 Hz.
// Targets (issue 8): <= 0.25 ms per frame on the host, <= 3 M instructions (callgrind).
// Baseline, measured in the same run (self-written): the same FramePipeline without
// tracking or history, i.e. a full detector scan and a full P3P search on every frame.
//
//   bench_follower [--frames N] [--no-callgrind]
//   bench_follower --callgrind-child MODE FILE   (run by the bench itself under valgrind)
//
// Each timed call starts with the frame evicted from the caches (fresh from the camera's
// DMA); the follower's own tables stay warm, as in a running loop. Time per frame: the
// fastest of three runs from the same state (see time_path).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tandem/follower/follower.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"
#include "tandem/test/bench.hpp"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define TANDEM_HAVE_CALLGRIND 1
#endif

using namespace tandem;
using Clock = test::BenchClock;
using test::evict;
using test::quantiles;
using test::Quantiles;

namespace {

constexpr int kW = 640, kH = 480;
constexpr int kCallgrindFrames = 60;

vision::ImageView view(const std::vector<uint8_t>& f) {
  return {f.data(), kW, kH, kW, vision::PixelFormat::BayerRggb};
}

uint64_t capture_us(int i) {
  return 1000000 + uint64_t(i) * 16667;
}

// The two ways of processing a frame; run(i, frame) returns whether it gave a pose.
struct FollowerPath {
  follower::Follower f{follower::FollowerConfig{}};
  msg::NavState nav;
  FollowerPath() {
    nav.flags.set(msg::NavFlags::kFlying, true);
    nav.ctrl_state = msg::CtrlState::Hovering;  // the take-off is over
    f.on_operator(follower::OperatorCommand::Start, 0);
    f.on_navstate(nav, capture_us(0));
  }
  bool run(int i, const std::vector<uint8_t>& px) {
    if (i % 3 == 0) f.on_navstate(nav, capture_us(i));  // navdata between frames
    const bool ok = f.on_frame(view(px), capture_us(i), capture_us(i) + 3000).pose_valid;
    (void)f.command(capture_us(i) + 3000);
    return ok;
  }
};

follower::PipelineConfig baseline_config() {
  follower::PipelineConfig c;
  c.track = false;
  c.use_history = false;
  return c;
}

struct BaselinePath {
  follower::FramePipeline p{baseline_config()};
  bool run(int i, const std::vector<uint8_t>& px) {
    return p.process(view(px), capture_us(i)).status == follower::FrameStatus::Ok;
  }
};

template <class Path>
int run_child(const std::vector<std::vector<uint8_t>>& frames) {
  Path path;
  int ok = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
#ifdef TANDEM_HAVE_CALLGRIND
    CALLGRIND_ZERO_STATS;
    CALLGRIND_TOGGLE_COLLECT;
#endif
    ok += path.run(int(i), frames[i]);
#ifdef TANDEM_HAVE_CALLGRIND
    CALLGRIND_TOGGLE_COLLECT;
    CALLGRIND_DUMP_STATS;
#endif
  }
  return ok;
}

// Child: the frames from FILE through one path, counters dumped after every frame.
int callgrind_child(const std::string& mode, const std::string& file) {
#ifdef TANDEM_HAVE_CALLGRIND
  const std::vector<std::vector<uint8_t>> frames = test::read_frames(file, size_t(kW) * kH);
  const int ok =
      mode == "follower" ? run_child<FollowerPath>(frames) : run_child<BaselinePath>(frames);
  std::printf("%d\n", ok);
  return 0;
#else
  (void)mode;
  (void)file;
  return 2;
#endif
}

// Per frame the fastest of three runs, each from a copy of the state before the frame (the
// copy is made outside the timing; the machine is shared, so single runs carry other
// processes' preemptions), the frame evicted before each run.
template <class Path>
std::vector<double> time_path(const std::vector<std::vector<uint8_t>>& frames, int* ok) {
  Path path;
  std::vector<double> us;
  *ok = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    double best = 1e30;
    bool pose = false;
    for (int r = 0; r < 3; ++r) {
      Path trial = path;
      evict(frames[i]);
      const auto t0 = Clock::now();
      pose = trial.run(int(i), frames[i]);
      best = std::min(best, test::elapsed_us(t0));
      if (r == 2) path = std::move(trial);
    }
    *ok += pose;
    us.push_back(best);
  }
  return us;
}

}  // namespace

int main(int argc, char** argv) {
  int n_frames = 600;
  bool callgrind = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--callgrind-child" && i + 2 < argc) return callgrind_child(argv[i + 1], argv[i + 2]);
    if (a == "--frames" && i + 1 < argc) {
      n_frames = std::max(kCallgrindFrames, std::atoi(argv[++i]));
    } else if (a == "--no-callgrind") {
      callgrind = false;
    } else {
      std::fprintf(stderr, "usage: bench_follower [--frames N] [--no-callgrind]\n");
      return 2;
    }
  }
  render::Renderer renderer;
  std::vector<std::vector<uint8_t>> frames;
  const render::HoverSequence seq(31, render::HoverOptions{});
  for (int i = 0; i < n_frames; ++i)
    frames.push_back(renderer.render(seq.frame(i), nullptr));
  std::printf(
      "bench_follower: %d rendered 640x480 RGGB frames, hover 1.6 m behind the leader, 60 Hz,\n"
      "reference camera, 8 clutter objects; frame evicted from the caches before each call;\n"
      "time per frame: fastest of 3 runs from the same state\n\n",
      n_frames);

  int ok_f = 0, ok_b = 0;
  const Quantiles f = quantiles(time_path<FollowerPath>(frames, &ok_f));
  const Quantiles b = quantiles(time_path<BaselinePath>(frames, &ok_b));
  std::vector<double> ins_f, ins_b;
  if (callgrind) {
    const std::string file =
        (std::filesystem::temp_directory_path() / "tandem_bench_follower_frames.raw").string();
    test::write_frames(file, frames, kCallgrindFrames);
    ins_f = test::callgrind_per_frame("bench_follower", "follower", file);
    ins_b = test::callgrind_per_frame("bench_follower", "baseline", file);
    std::filesystem::remove(file);
  }
  const Quantiles qf = quantiles(ins_f), qb = quantiles(ins_b);
  std::printf(
      "| path | poses | median us | p99 us | mean us | max us | instructions/frame mean (max) "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  auto row = [&](const char* name, int ok, const Quantiles& t, const Quantiles& ins) {
    std::printf("| %s | %d / %d | %.1f | %.1f | %.1f | %.1f | ", name, ok, n_frames, t.median,
                t.p99, t.mean, t.max);
    if (ins.mean > 0) {
      std::printf("%.2f M (%.2f M) |\n", ins.mean * 1e-6, ins.max * 1e-6);
    } else {
      std::printf("not measured (no valgrind) |\n");
    }
  };
  row("Follower::on_frame + command (tracking, history)", ok_f, f, qf);
  row("baseline (self-written): full scan + full P3P search", ok_b, b, qb);
  std::printf("\nfollower / baseline time (median): %.2f\n", f.median / b.median);
  if (qf.mean > 0)
    std::printf("follower / baseline instructions (mean): %.2f\n", qf.mean / qb.mean);
  std::printf("targets: <= 250 us per frame (p99 %.1f us: %s), <= 3 M instructions (max %s)\n",
              f.p99, f.p99 <= 250 ? "met" : "MISSED",
              qf.mean > 0 ? (qf.max <= 3e6 ? "met" : "MISSED") : "not measured");
  return 0;
}
