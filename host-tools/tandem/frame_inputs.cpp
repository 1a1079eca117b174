#include "frame_inputs.hpp"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tandem/imageio/file_bytes.hpp"
#include "tandem/imageio/frame_file.hpp"
#include "tandem/imageio/image_files.hpp"
#include "verbs.hpp"

namespace tandem::cli {

std::vector<FrameInput> expand_frame_inputs(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::vector<FrameInput> out;
  for (const auto& a : args) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> files;
      for (const auto& e : fs::directory_iterator(a, ec)) {
        if (e.is_regular_file() && imageio::is_frame_file(e.path().string())) {
          files.push_back(e.path().string());
        }
      }
      if (ec) {
        out.push_back({a, a + ": cannot list directory (" + ec.message() + ")"});
        continue;
      }
      std::sort(files.begin(), files.end());
      if (files.empty()) out.push_back({a, a + ": no frame files (.pgm, .png, .yuyv, .yuv)"});
      for (auto& f : files)
        out.push_back({f, ""});
    } else if (fs::exists(a, ec)) {
      out.push_back({a, ""});
    } else {
      out.push_back({a, a + ": no such file or directory"});
    }
  }
  return out;
}

FrameLoopCounts for_each_frame(
    const std::vector<std::string>& args, const imageio::FrameOptions& options,
    const std::string& verb, bool json,
    const std::function<void(const std::string& path, const imageio::Frame& frame, double load_ms)>&
        on_frame,
    const std::function<void(const std::string& path, const std::string& error)>& on_error) {
  // Every frame allocates and frees buffers of ~300 KB (640x480 Bayer). By default glibc
  // hands such blocks back to the kernel when they are freed, and the next frame faults the
  // pages in again: measured 1.8 ms of a 1.9 ms frame. Keep them in the process instead.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  FrameLoopCounts counts;
  for (const auto& in : expand_frame_inputs(args)) {
    std::string error = in.error;
    imageio::Frame frame;
    const auto t0 = std::chrono::steady_clock::now();
    if (error.empty()) {
      try {
        frame = imageio::load_frame(in.path, options);
      } catch (const imageio::ImageError& e) {
        error = e.what();
      }
    }
    if (!error.empty()) {
      ++counts.failed;
      std::cerr << "tandem " << verb << ": " << error << "\n";
      if (json) std::cout << nlohmann::json{{"file", in.path}, {"error", error}}.dump() << "\n";
      std::cout.flush();
      if (on_error) on_error(in.path, error);
      continue;
    }
    ++counts.frames;
    const auto t1 = std::chrono::steady_clock::now();
    on_frame(in.path, frame, std::chrono::duration<double, std::milli>(t1 - t0).count());
    std::cout.flush();
  }
  return counts;
}

void report_failed_inputs(const FrameLoopCounts& counts, const std::string& verb, Context& ctx) {
  if (counts.failed == 0) return;
  std::cerr << "tandem " << verb << ": " << counts.failed << " of "
            << (counts.failed + counts.frames) << " inputs could not be processed\n";
  ctx.exit_code = Exit::Failed;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Failure(path + ": cannot open for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<uint8_t> read_binary_file(const std::string& path) {
  try {
    return imageio::read_file_bytes(path);
  } catch (const imageio::ImageError& e) {
    throw Failure(e.what());
  }
}

void parse_size(const std::string& text, const std::string& option, int* w, int* h) {
  const size_t x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    size_t n1 = 0, n2 = 0;
    *w = std::stoi(text.substr(0, x), &n1);
    *h = std::stoi(text.substr(x + 1), &n2);
    if (n1 != x || n2 != text.size() - x - 1 || *w <= 0 || *h <= 0)
      throw std::invalid_argument("bad");
  } catch (const std::exception&) {
    throw Failure(option + " expects WIDTHxHEIGHT, e.g. 640x480 (got '" + text + "')", Exit::Usage);
  }
  if ((*w & 1) || (*h & 1)) throw Failure(option + ": width and height must be even", Exit::Usage);
}

}  // namespace tandem::cli
