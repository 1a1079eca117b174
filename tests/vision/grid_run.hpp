// One cell of the scenario grid (render/scenario_grid.hpp): render its frames with and
// without the pattern, run the detector with the built-in colour model, count. Shared by
// the fixed-seed sample in make test (grid_test.cpp) and bench_vision_grid.
#pragma once

#include <stdint.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "pose_judge.hpp"
#include "scoring.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenario_grid.hpp"
#include "tandem/vision/detector.hpp"

namespace tandem::vision_scoring {

struct CellResult {
  int frames = 0, detected = 0, ambiguous = 0;   // pattern shown
  int fp_frames = 0, false_positive = 0;         // pattern hidden
  std::vector<uint64_t> missed_seeds, fp_seeds;  // for a look (tandem render --grid-cell)
  // With a PoseJudge: pattern frames detected that also give an ok pose, and pattern-free
  // frames that give one (mount's up / IMU gravity): what the follower acts on.
  int pose_ok_mount = 0, pose_ok_gravity = 0, pose_fp_mount = 0, pose_fp_gravity = 0;
};

// One frame's counts into `out`.
inline void tally(const vision::Detection& d, const render::GroundTruth& t,
                  const render::Scene& scene, uint64_t seed, PoseJudge* judge, CellResult* out) {
  const FrameScore sc = score(d, t, 0.5);
  const PoseVerdict v = judge && sc.claimed ? judge->judge(d, scene) : PoseVerdict{};
  if (t.pattern_present) {
    ++out->frames;
    out->detected += sc.detected ? 1 : 0;
    out->ambiguous += sc.detected && d.status == vision::DetectionStatus::Ambiguous ? 1 : 0;
    out->pose_ok_mount += sc.detected && v.ok_mount_up ? 1 : 0;
    out->pose_ok_gravity += sc.detected && v.ok_gravity ? 1 : 0;
    if (!sc.detected) out->missed_seeds.push_back(seed);
  } else {
    ++out->fp_frames;
    out->false_positive += sc.claimed ? 1 : 0;
    out->pose_fp_mount += v.ok_mount_up ? 1 : 0;
    out->pose_fp_gravity += v.ok_gravity ? 1 : 0;
    if (sc.claimed) out->fp_seeds.push_back(seed);
  }
}

// Seeds: frame i of cell c is seed_base + 1 000 000 c + i with the pattern, + 500 000
// without.
inline void save_frame(const std::string& dir, uint64_t seed, const std::vector<uint8_t>& frame,
                       const render::GroundTruth& t) {
  const std::string base = dir + "/" + std::to_string(seed);
  if (FILE* f = std::fopen((base + ".pgm").c_str(), "wb")) {
    std::fprintf(f, "P5\n# tandem render bayer=%s\n%d %d\n255\n", vision::to_string(t.format),
                 t.width, t.height);
    std::fwrite(frame.data(), 1, frame.size(), f);
    std::fclose(f);
  }
  if (FILE* f = std::fopen((base + ".json").c_str(), "w")) {
    const std::string j = render::to_json(t).dump(1);
    std::fwrite(j.data(), 1, j.size(), f);
    std::fclose(f);
  }
}

inline uint64_t grid_seed(uint64_t seed_base, int cell, int i, bool pattern) {
  return seed_base + 1000000ull * uint64_t(cell) + (pattern ? 0u : 500000u) + uint64_t(i);
}

// `save_dir` non-empty: every frame is also written there as SEED.pgm (raw, the Bayer
// phase in a comment as `tandem render` writes it) and SEED.json (ground truth), for
// `tandem detect --report` or a look.
inline CellResult run_grid_cell(const render::GridCell& cell, int cell_index, int frames,
                                int fp_frames, uint64_t seed_base, vision::Detector* det,
                                render::Renderer* r, const std::string& save_dir = "",
                                PoseJudge* judge = nullptr) {
  CellResult out;
  std::vector<uint8_t> frame(size_t(det->width()) * size_t(det->height()));
  for (int pass = 0; pass < 2; ++pass) {
    const bool pattern = pass == 0;
    for (int i = 0; i < (pattern ? frames : fp_frames); ++i) {
      const uint64_t seed = grid_seed(seed_base, cell_index, i, pattern);
      const render::GridConditions c = render::draw_grid_conditions(cell, seed);
      const render::Scene s = render::grid_scene(c, seed, pattern);
      const render::GroundTruth t = r->render(s, frame.data(), frame.size());
      const vision::Detection& d =
          det->detect({frame.data(), det->width(), det->height(), det->width(), s.sensor.format});
      if (!save_dir.empty()) save_frame(save_dir, seed, frame, t);
      tally(d, t, s, seed, judge, &out);
    }
  }
  return out;
}

// What score() needs of a truth file save_frame() wrote.
inline render::GroundTruth truth_from_json(const nlohmann::json& j) {
  render::GroundTruth t;
  t.width = j.at("width").get<int>();
  t.height = j.at("height").get<int>();
  vision::parse_pixel_format(j.at("format").get<std::string>(), &t.format);
  t.pattern_present = j.at("pattern_present").get<bool>();
  const auto& balls = j.at("balls");
  for (size_t i = 0; i < 3 && i < balls.size(); ++i) {
    const auto& b = balls[i];
    auto& o = t.balls[i];
    auto v2 = [](const nlohmann::json& v) { return Eigen::Vector2d(v[0], v[1]); };
    o.centre_px = v2(b.at("centre_px"));
    o.exposure_centroid_px = v2(b.at("exposure_centroid_px"));
    o.radius_px = b.at("radius_px").get<double>();
    o.in_image = b.at("in_image").get<bool>();
    o.visible = b.at("visible").get<bool>();
    o.unoccluded_fraction = b.at("unoccluded_fraction").get<double>();
  }
  return t;
}

// The rebuilt scene puts the pattern where the saved truth says (to 1 um): the frame was
// rendered from this scene.
inline bool same_pose(const render::Scene& s, const nlohmann::json& j) {
  const Eigen::Vector3d t =
      (s.world_from_camera.inverse() * s.world_from_leader * s.pattern.leader_from_pattern)
          .translation();
  if (!j.contains("pose") || !j["pose"].contains("camera_from_pattern")) return false;
  const auto& saved = j["pose"]["camera_from_pattern"].value("translation_m", nlohmann::json{});
  if (saved.size() != 3) return false;
  return (t - Eigen::Vector3d(saved[0], saved[1], saved[2])).norm() < 1e-6;
}

// The 8-bit raw body of a P5 PGM save_frame() wrote (header: magic, one comment, size,
// maxval); empty if it is not one.
inline std::vector<uint8_t> read_saved_pgm(const std::string& path, size_t size) {
  std::ifstream in(path, std::ios::binary);
  std::string line[4];
  for (auto& l : line)
    std::getline(in, l);
  std::vector<uint8_t> body(size);
  if (line[0] != "P5" || line[3] != "255") return {};
  in.read(reinterpret_cast<char*>(body.data()), std::streamsize(size));
  if (size_t(in.gcount()) != size) body.clear();
  return body;
}

// The frames of one cell saved with save_frame() (DIR/SEED.pgm + SEED.json), scored as
// run_grid_cell() scores them: the detector's changes tried on the same frames without
// rendering them again. Unreadable frames are counted in *bad. The scene (for the pose
// judge's gravity) is rebuilt from the cell and the seed, without rendering.
inline CellResult score_saved_cell(const std::string& dir, const render::GridCell& cell,
                                   vision::Detector* det, int* bad, PoseJudge* judge = nullptr) {
  CellResult out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".pgm") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream js(std::filesystem::path(f).replace_extension(".json"));
    const nlohmann::json j = nlohmann::json::parse(js, nullptr, false);
    const std::vector<uint8_t> frame =
        read_saved_pgm(f.string(), size_t(det->width()) * size_t(det->height()));
    if (j.is_discarded() || frame.empty()) {
      ++*bad;
      continue;
    }
    const render::GroundTruth t = truth_from_json(j);
    const uint64_t seed = std::stoull(f.stem().string());
    const vision::Detection& d =
        det->detect({frame.data(), det->width(), det->height(), det->width(), t.format});
    render::Scene scene;
    if (judge) {
      scene = render::grid_scene(render::draw_grid_conditions(cell, seed), seed, t.pattern_present);
      if (!same_pose(scene, j)) {
        std::fprintf(stderr, "%s: not the scene its seed gives (another renderer's frame?)\n",
                     f.string().c_str());
        ++*bad;
        continue;
      }
    }
    tally(d, t, scene, seed, judge, &out);
  }
  return out;
}

}  // namespace tandem::vision_scoring
