// bench_vision_grid (make bench): the detector with the built-in colour model (no
// calibration) across the scenario grid (render/scenario_grid.hpp, docs/vision.md
// "Scenario grid"). Per cell: frames with all three balls found, and frames without the
// pattern that claim it. Goal: >= 99 % and < 0.1 % in every cell. Beside it, what the
// follower would act on (pose_judge.hpp): detected frames that also give an ok pose, and
// pattern-free frames that give one, with the mount's up and with the IMU's gravity.
//   bench_vision_grid [--frames N] [--fp-frames N] [--seed-base S] [--cell TEXT] [--seeds]
//                     [--jobs N]     (cells on N threads, default every core; the figures
//                                     do not depend on N)
//                     [--save DIR]   (every frame as SEED.pgm + SEED.json)
//                     [--load DIR]   (score the frames --save wrote instead of rendering)
// Each cell runs on a detector, renderer and pose judge of its own, so a cell's counts do
// not depend on which cells ran before it (the white balance's hold carries over frames).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "grid_run.hpp"

using namespace tandem;

namespace {

struct Options {
  int frames = 300, fp_frames = -1;
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));  // every core
  uint64_t seed_base = 7000000000ull;
  std::string only, save, load;
  bool seeds = false;
};

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--frames" && more) {
      o->frames = std::atoi(argv[++i]);
    } else if (a == "--fp-frames" && more) {
      o->fp_frames = std::atoi(argv[++i]);
    } else if (a == "--seed-base" && more) {
      o->seed_base = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--cell" && more) {
      o->only = argv[++i];
    } else if (a == "--save" && more) {
      o->save = argv[++i];
    } else if (a == "--load" && more) {
      o->load = argv[++i];
    } else if (a == "--jobs" && more) {
      o->jobs = std::atoi(argv[++i]);
    } else if (a == "--seeds") {
      o->seeds = true;
    } else {
      return false;
    }
  }
  if (o->fp_frames < 0) o->fp_frames = o->frames;
  return o->frames >= 0 && o->jobs >= 1;
}

// The cells to run: those whose name has --cell's text, and with --load those saved.
std::vector<size_t> chosen_cells(const std::vector<render::GridCell>& cells, const Options& o) {
  std::vector<size_t> out;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!o.only.empty() && cells[c].name.find(o.only) == std::string::npos) continue;
    if (!o.load.empty() && !std::filesystem::is_directory(o.load + "/cell" + std::to_string(c)))
      continue;
    out.push_back(c);
  }
  return out;
}

// One cell, rendered (or loaded) and scored on objects of its own.
vision_scoring::CellResult run_cell(const render::GridCell& cell, size_t c, const Options& o) {
  vision::Detector det(640, 480, vision::ColorLut::from_model(vision::ColorModel{}));
  vision_scoring::PoseJudge judge;
  if (!o.load.empty()) {
    const std::string saved = o.load + "/cell" + std::to_string(c);
    int bad = 0;
    auto res = vision_scoring::score_saved_cell(saved, cell, &det, &bad, &judge);
    if (bad)
      std::fprintf(stderr, "bench_vision_grid: %d unreadable frames in %s\n", bad, saved.c_str());
    return res;
  }
  std::string dir;
  if (!o.save.empty()) {
    dir = o.save + "/cell" + std::to_string(c);
    std::filesystem::create_directories(dir);
  }
  render::Renderer r;
  return vision_scoring::run_grid_cell(cell, int(c), o.frames, o.fp_frames, o.seed_base, &det, &r,
                                       dir, &judge);
}

// Results in cell order, filled by the workers, read by the printer as they arrive.
struct Slots {
  std::vector<std::optional<vision_scoring::CellResult>> done;
  std::mutex m;
  std::condition_variable cv;
};

void worker(const std::vector<render::GridCell>& cells, const std::vector<size_t>& todo,
            const Options& o, std::atomic<size_t>* next, Slots* slots) {
  for (size_t k; (k = next->fetch_add(1)) < todo.size();) {
    auto res = run_cell(cells[todo[k]], todo[k], o);
    std::lock_guard<std::mutex> lock(slots->m);
    slots->done[k] = std::move(res);
    slots->cv.notify_all();
  }
}

struct Totals {
  double worst_rate = 2, worst_fp = -1;
  std::string worst_cell, worst_fp_cell, worst_pose_fp_cell;
  std::vector<double> rates;
  long all = 0, det = 0, fp_frames = 0, fp = 0;
  long ok_mount = 0, ok_gravity = 0, fp_mount = 0, fp_gravity = 0;
  int worst_pose_fp = -1;
};

// The cell's detection rate and false-positive rate (0 for a half with no frames).
double detection_rate(const vision_scoring::CellResult& res) {
  return res.frames ? double(res.detected) / res.frames : 0;
}
double false_positive_rate(const vision_scoring::CellResult& res) {
  return res.fp_frames ? double(res.false_positive) / res.fp_frames : 0;
}

void print_cell(const std::string& name, const vision_scoring::CellResult& res, bool seeds) {
  const double rate = detection_rate(res), fp = false_positive_rate(res);
  std::printf("%-22s %4d/%-4d %7.2f%% %5d %4d/%-4d %6.2f%% %5d %5d %5d %5d%s\n", name.c_str(),
              res.detected, res.frames, 100 * rate, res.ambiguous, res.false_positive,
              res.fp_frames, 100 * fp, res.pose_ok_mount, res.pose_ok_gravity, res.pose_fp_mount,
              res.pose_fp_gravity, rate >= 0.99 && fp < 0.001 ? "" : "  <- below goal");
  if (seeds) {
    for (uint64_t s : res.missed_seeds)
      std::printf("    missed seed %llu\n", static_cast<unsigned long long>(s));
    for (uint64_t s : res.fp_seeds)
      std::printf("    false-positive seed %llu\n", static_cast<unsigned long long>(s));
  }
  std::fflush(stdout);
}

void add(const std::string& name, const vision_scoring::CellResult& res, Totals* t) {
  const double rate = detection_rate(res), fp = false_positive_rate(res);
  t->rates.push_back(rate);
  if (rate < t->worst_rate) t->worst_rate = rate, t->worst_cell = name;
  if (fp > t->worst_fp) t->worst_fp = fp, t->worst_fp_cell = name;
  t->all += res.frames;
  t->det += res.detected;
  t->fp_frames += res.fp_frames;
  t->fp += res.false_positive;
  t->ok_mount += res.pose_ok_mount;
  t->ok_gravity += res.pose_ok_gravity;
  t->fp_mount += res.pose_fp_mount;
  t->fp_gravity += res.pose_fp_gravity;
  if (res.pose_fp_mount > t->worst_pose_fp)
    t->worst_pose_fp = res.pose_fp_mount, t->worst_pose_fp_cell = name;
}

void print_totals(Totals* t, double secs, int jobs) {
  std::sort(t->rates.begin(), t->rates.end());
  std::printf("all cells: %ld/%ld detected (%.2f %%), %ld/%ld false-positive frames (%.3f %%)\n",
              t->det, t->all, 100.0 * t->det / std::max(1L, t->all), t->fp, t->fp_frames,
              100.0 * t->fp / std::max(1L, t->fp_frames));
  std::printf(
      "worst cell: %s %.2f %%; median cell %.2f %%; worst false-positive cell: %s %.2f %%\n",
      t->worst_cell.c_str(), 100 * t->worst_rate, 100 * t->rates[t->rates.size() / 2],
      t->worst_fp_cell.c_str(), 100 * t->worst_fp);
  std::printf(
      "follower's pose step: of %ld detected frames, %ld give an ok pose with the mount's "
      "up, %ld with IMU gravity; pattern-free frames giving one: %ld/%ld with the mount's up "
      "(%.3f %%, worst cell %s %d), %ld with IMU gravity (%.3f %%)\n",
      t->det, t->ok_mount, t->ok_gravity, t->fp_mount, t->fp_frames,
      100.0 * t->fp_mount / std::max(1L, t->fp_frames), t->worst_pose_fp_cell.c_str(),
      t->worst_pose_fp, t->fp_gravity, 100.0 * t->fp_gravity / std::max(1L, t->fp_frames));
  std::printf("%.0f s (%.1f ms per frame, render + detect, on %d thread%s)\n", secs,
              1000 * secs / double(std::max(1L, t->all + t->fp_frames)), jobs,
              jobs == 1 ? "" : "s");
}

void print_header(const Options& o) {
  if (o.load.empty()) {
    std::printf(
        "scenario grid: %d frames with the pattern and %d without per cell, seed base %llu\n",
        o.frames, o.fp_frames, static_cast<unsigned long long>(o.seed_base));
  } else {
    std::printf("scenario grid: the frames saved in %s\n", o.load.c_str());
  }
  // Pose columns: ok poses with the mount's up (m) and with IMU gravity (g).
  std::printf("%-22s %9s %8s %5s %9s %7s %5s %5s %5s %5s\n", "cell", "detected", "rate", "amb",
              "false pos", "rate", "ok m", "ok g", "fp m", "fp g");
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o) || (!o.save.empty() && !o.load.empty())) {
    std::fprintf(stderr,
                 "usage: bench_vision_grid [--frames N] [--fp-frames N] [--seed-base S] "
                 "[--cell TEXT] [--seeds] [--jobs N] [--save DIR | --load DIR]\n");
    return 2;
  }
  const auto cells = render::scenario_grid_cells();
  const std::vector<size_t> todo = chosen_cells(cells, o);
  if (todo.empty()) {
    if (o.load.empty())
      std::fprintf(stderr, "bench_vision_grid: no cell matches '%s'\n", o.only.c_str());
    else
      std::fprintf(stderr, "bench_vision_grid: no saved cell (DIR/cellK/) in %s matches '%s'\n",
                   o.load.c_str(), o.only.c_str());
    return 2;
  }
  print_header(o);
  const auto t0 = std::chrono::steady_clock::now();
  Slots slots;
  slots.done.resize(todo.size());
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(o.jobs, int(todo.size())); ++j)
    pool.emplace_back(worker, std::cref(cells), std::cref(todo), std::cref(o), &next, &slots);
  Totals t;
  for (size_t k = 0; k < todo.size(); ++k) {
    std::unique_lock<std::mutex> lock(slots.m);
    slots.cv.wait(lock, [&] { return slots.done[k].has_value(); });
    const vision_scoring::CellResult res = *slots.done[k];
    lock.unlock();
    print_cell(cells[todo[k]].name, res, o.seeds);
    add(cells[todo[k]].name, res, &t);
  }
  for (auto& th : pool)
    th.join();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_totals(&t, secs, int(pool.size()));
  return 0;
}
