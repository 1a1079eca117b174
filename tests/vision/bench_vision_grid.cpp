// bench_vision_grid (make bench): the detector with the built-in colour model (no
// calibration) across the scenario grid (render/scenario_grid.hpp, docs/vision.md
// "Scenario grid"). Per cell: frames with all three balls found, and frames without the
// pattern that claim it. Goal: >= 99 % and < 0.1 % in every cell. Beside it, what the
// follower would act on (pose_judge.hpp): detected frames that also give an ok pose, and
// pattern-free frames that give one, with the mount's up and with the IMU's gravity.
//   bench_vision_grid [--frames N] [--fp-frames N] [--seed-base S] [--cell TEXT] [--seeds]
//                     [--save DIR]   (every frame as SEED.pgm + SEED.json)
//                     [--load DIR]   (score the frames --save wrote instead of rendering)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "grid_run.hpp"

using namespace tandem;

int main(int argc, char** argv) {
  int frames = 300, fp_frames = -1;
  uint64_t seed_base = 7000000000ull;
  std::string only, save, load;
  bool seeds = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--frames" && more) {
      frames = std::atoi(argv[++i]);
    } else if (a == "--fp-frames" && more) {
      fp_frames = std::atoi(argv[++i]);
    } else if (a == "--seed-base" && more) {
      seed_base = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--cell" && more) {
      only = argv[++i];
    } else if (a == "--save" && more) {
      save = argv[++i];
    } else if (a == "--load" && more) {
      load = argv[++i];
    } else if (a == "--seeds") {
      seeds = true;
    } else {
      std::fprintf(stderr,
                   "usage: bench_vision_grid [--frames N] [--fp-frames N] [--seed-base S] "
                   "[--cell TEXT] [--seeds] [--save DIR | --load DIR]\n");
      return 2;
    }
  }
  if (fp_frames < 0) fp_frames = frames;
  vision::Detector det(640, 480, vision::ColorLut::from_model(vision::ColorModel{}));
  render::Renderer r;
  vision_scoring::PoseJudge judge;
  const auto cells = render::scenario_grid_cells();
  if (load.empty()) {
    std::printf(
        "scenario grid: %d frames with the pattern and %d without per cell, seed base %llu\n",
        frames, fp_frames, static_cast<unsigned long long>(seed_base));
  } else {
    std::printf("scenario grid: the frames saved in %s\n", load.c_str());
  }
  // Pose columns: ok poses with the mount's up (m) and with IMU gravity (g).
  std::printf("%-22s %9s %8s %5s %9s %7s %5s %5s %5s %5s\n", "cell", "detected", "rate", "amb",
              "false pos", "rate", "ok m", "ok g", "fp m", "fp g");
  const auto t0 = std::chrono::steady_clock::now();
  double worst_rate = 2, worst_fp = -1;
  std::string worst_cell, worst_fp_cell;
  std::vector<double> rates;
  long all = 0, all_det = 0, all_fp_frames = 0, all_fp = 0;
  long pose_ok_mount = 0, pose_ok_gravity = 0, pose_fp_mount = 0, pose_fp_gravity = 0;
  int worst_pose_fp = -1;
  std::string worst_pose_fp_cell;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!only.empty() && cells[c].name.find(only) == std::string::npos) continue;
    std::string dir;
    if (!save.empty()) {
      dir = save + "/cell" + std::to_string(c);
      std::filesystem::create_directories(dir);
    }
    int bad = 0;
    const std::string saved = load + "/cell" + std::to_string(c);
    if (!load.empty() && !std::filesystem::is_directory(saved)) continue;
    const auto res = load.empty()
                         ? vision_scoring::run_grid_cell(cells[c], int(c), frames, fp_frames,
                                                         seed_base, &det, &r, dir, &judge)
                         : vision_scoring::score_saved_cell(saved, cells[c], &det, &bad, &judge);
    if (bad)
      std::fprintf(stderr, "bench_vision_grid: %d unreadable frames in %s\n", bad, saved.c_str());
    const double rate = res.frames ? double(res.detected) / res.frames : 0;
    const double fp = res.fp_frames ? double(res.false_positive) / res.fp_frames : 0;
    std::printf("%-22s %4d/%-4d %7.2f%% %5d %4d/%-4d %6.2f%% %5d %5d %5d %5d%s\n",
                cells[c].name.c_str(), res.detected, res.frames, 100 * rate, res.ambiguous,
                res.false_positive, res.fp_frames, 100 * fp, res.pose_ok_mount, res.pose_ok_gravity,
                res.pose_fp_mount, res.pose_fp_gravity,
                rate >= 0.99 && fp < 0.001 ? "" : "  <- below goal");
    if (seeds) {
      for (uint64_t s : res.missed_seeds)
        std::printf("    missed seed %llu\n", static_cast<unsigned long long>(s));
      for (uint64_t s : res.fp_seeds)
        std::printf("    false-positive seed %llu\n", static_cast<unsigned long long>(s));
    }
    std::fflush(stdout);
    rates.push_back(rate);
    if (rate < worst_rate) {
      worst_rate = rate;
      worst_cell = cells[c].name;
    }
    if (fp > worst_fp) {
      worst_fp = fp;
      worst_fp_cell = cells[c].name;
    }
    all += res.frames;
    all_det += res.detected;
    all_fp_frames += res.fp_frames;
    all_fp += res.false_positive;
    pose_ok_mount += res.pose_ok_mount;
    pose_ok_gravity += res.pose_ok_gravity;
    pose_fp_mount += res.pose_fp_mount;
    pose_fp_gravity += res.pose_fp_gravity;
    if (res.pose_fp_mount > worst_pose_fp) {
      worst_pose_fp = res.pose_fp_mount;
      worst_pose_fp_cell = cells[c].name;
    }
  }
  if (rates.empty()) {
    std::fprintf(stderr, "bench_vision_grid: no cell matches '%s'\n", only.c_str());
    return 2;
  }
  std::sort(rates.begin(), rates.end());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("all cells: %ld/%ld detected (%.2f %%), %ld/%ld false-positive frames (%.3f %%)\n",
              all_det, all, 100.0 * all_det / std::max(1L, all), all_fp, all_fp_frames,
              100.0 * all_fp / std::max(1L, all_fp_frames));
  std::printf(
      "worst cell: %s %.2f %%; median cell %.2f %%; worst false-positive cell: %s %.2f %%\n",
      worst_cell.c_str(), 100 * worst_rate, 100 * rates[rates.size() / 2], worst_fp_cell.c_str(),
      100 * worst_fp);
  std::printf(
      "follower's pose step: of %ld detected frames, %ld give an ok pose with the mount's "
      "up, %ld with IMU gravity; pattern-free frames giving one: %ld/%ld with the mount's up "
      "(%.3f %%, worst cell %s %d), %ld with IMU gravity (%.3f %%)\n",
      all_det, pose_ok_mount, pose_ok_gravity, pose_fp_mount, all_fp_frames,
      100.0 * pose_fp_mount / std::max(1L, all_fp_frames), worst_pose_fp_cell.c_str(),
      worst_pose_fp, pose_fp_gravity, 100.0 * pose_fp_gravity / std::max(1L, all_fp_frames));
  std::printf("%.0f s (%.1f ms per frame, render + detect)\n", secs,
              1000 * secs / double(std::max(1L, all + all_fp_frames)));
  return 0;
}
