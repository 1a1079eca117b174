// What the bench_* programs measure with (tandem_test_support): quantiles, cache
// eviction, best-of-3 timing, and instructions per frame under callgrind. The machine is
// shared, so single timings carry other processes' preemptions: the benches take the
// fastest of three and report medians and p99.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace tandem::test {

using BenchClock = std::chrono::steady_clock;

struct Quantiles {
  double median = 0, p99 = 0, mean = 0, max = 0;
};

// All zero for no samples.
inline Quantiles quantiles(std::vector<double> v) {
  Quantiles q;
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  q.median = v[v.size() / 2];
  q.p99 = v[std::min(v.size() - 1, size_t(0.99 * double(v.size())))];
  q.max = v.back();
  for (double x : v)
    q.mean += x / double(v.size());
  return q;
}

// The sample at rank q * n (q in [0, 1]); `empty` for no samples.
inline double quantile(std::vector<double> v, double q, double empty = NAN) {
  if (v.empty()) return empty;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

// Evicts the bytes from every cache level, as when a camera's DMA has just written a
// frame; the measured code's own tables stay warm, as in a running loop.
inline void evict(const std::vector<uint8_t>& bytes) {
#if defined(__x86_64__) || defined(__i386__)
  for (size_t i = 0; i < bytes.size(); i += 64)
    _mm_clflush(bytes.data() + i);
  _mm_mfence();
#else
  (void)bytes;
#endif
}

inline double elapsed_us(BenchClock::time_point t0) {
  return std::chrono::duration<double, std::micro>(BenchClock::now() - t0).count();
}

// One call of f with `frame` evicted first (us).
template <class F>
double cold_us(const std::vector<uint8_t>& frame, F f) {
  evict(frame);
  const auto t0 = BenchClock::now();
  f();
  return elapsed_us(t0);
}

// The fastest of three calls of f in a row (us).
template <class F>
double best_of_3_us(F f) {
  double best = 1e30;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = BenchClock::now();
    f();
    best = std::min(best, elapsed_us(t0));
  }
  return best;
}

inline bool have_valgrind() {
  return std::system("valgrind --version > /dev/null 2>&1") == 0;
}

// The first n frames, back to back, for a callgrind child to read.
inline void write_frames(const std::string& file, const std::vector<std::vector<uint8_t>>& frames,
                         size_t n) {
  std::ofstream out(file, std::ios::binary);
  for (size_t i = 0; i < n && i < frames.size(); ++i)
    out.write(reinterpret_cast<const char*>(frames[i].data()), std::streamsize(frames[i].size()));
}

// The frames a write_frames() file holds.
inline std::vector<std::vector<uint8_t>> read_frames(const std::string& file, size_t frame_bytes) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::vector<uint8_t>> frames;
  std::vector<uint8_t> f(frame_bytes);
  while (in.read(reinterpret_cast<char*>(f.data()), std::streamsize(f.size())))
    frames.push_back(f);
  return frames;
}

// Runs this program again under callgrind as `<self> --callgrind-child MODE FILE`, with
// collection off at start; the child switches it on around each frame and dumps the
// counters after it (CALLGRIND_DUMP_STATS). Returns the instructions of each dump (one
// file each), in no particular order; empty if valgrind did not run. `name` keeps the
// benches' scratch folders apart.
inline std::vector<double> callgrind_per_frame(const std::string& name, const std::string& mode,
                                               const std::string& frames_file) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("tandem_" + name + "_" + mode);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd =
      "valgrind --tool=callgrind --collect-atstart=no --dump-instr=no --callgrind-out-file=" +
      (dir / "cg.out").string() + " " + fs::read_symlink("/proc/self/exe").string() +
      " --callgrind-child " + mode + " " + frames_file + " > /dev/null 2> " +
      (dir / "log").string();
  std::vector<double> per_frame;
  if (std::system(cmd.c_str()) == 0) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string().rfind("cg.out.", 0) != 0) continue;
      std::ifstream in(e.path());
      std::string line;
      while (std::getline(in, line)) {
        if (line.rfind("summary:", 0) == 0 || line.rfind("totals:", 0) == 0) {
          per_frame.push_back(std::atof(line.c_str() + line.find(':') + 1));
          break;
        }
      }
    }
  }
  fs::remove_all(dir);
  return per_frame;
}

}  // namespace tandem::test
