// tandem pose end to end: frames rendered by `tandem render` at known poses, the verb's
// positions and yaws against the ground truth written beside them, and its error handling
// (bad frames named and skipped, malformed configuration a usage error).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using Run = tandem::test::CliRun;
using tandem::test::json_lines;

const std::string kConfig = TANDEM_CONFIG_DIR;
const std::string kCamera = " --camera " + kConfig + "/camera_info.yaml";

const tandem::test::CliSandbox& sandbox() {
  static const tandem::test::CliSandbox box(TANDEM_BIN, "pose-cli");
  return box;
}
Run run(const std::string& args) {
  return sandbox().run(args);
}
fs::path fresh_dir(const std::string& name) {
  return sandbox().fresh_dir(name);
}

struct Shot {
  const char* name;
  double x, y, z, yaw_deg;
  int seed;
};

// Renders `shot` into `dir`; returns the ground truth's pose object.
nlohmann::json render(const fs::path& dir, const Shot& s, const std::string& extra = "") {
  const fs::path f = dir / (std::string(s.name) + ".pgm");
  char pose[96];
  std::snprintf(pose, sizeof pose, "%.3f,%.3f,%.3f --yaw %.2f", s.x, s.y, s.z, s.yaw_deg);
  const Run r = run("render --pose " + std::string(pose) + " --seed " + std::to_string(s.seed) +
                    " --out " + f.string() + extra);
  REQUIRE(r.status == 0);
  std::ifstream tj(dir / (std::string(s.name) + ".json"));
  return nlohmann::json::parse(tj)["pose"];
}

double distance(const nlohmann::json& a, const nlohmann::json& b) {
  double s = 0;
  for (int i = 0; i < 3; ++i)
    s += std::pow(a[i].get<double>() - b[i].get<double>(), 2);
  return std::sqrt(s);
}

const nlohmann::json* line_for(const std::vector<nlohmann::json>& lines, const fs::path& file) {
  for (const auto& j : lines)
    if (j["file"] == file.string()) return &j;
  return nullptr;
}

// Within 3 cm and 1 degree at 1.4-2 m: the 200-frame sequence of docs/pose.md §9 has a
// worst position error of 1.5 cm.
constexpr double kMaxPositionErrorM = 0.03;
constexpr double kMaxYawErrorDeg = 1.0;

}  // namespace

TEST_CASE("tandem pose over a directory of rendered frames matches the ground truth",
          "[pose][cli]") {
  const fs::path d = fresh_dir("truth");
  const Shot shots[] = {
      {"f0", 1.6, 0.0, 0.0, 0.0, 11},
      {"f1", 1.6, 0.10, 0.05, 5.0, 12},
      {"f2", 1.4, -0.1, -0.05, -4.0, 13},
      {"f3", 2.0, 0.05, 0.10, 2.0, 14},
  };
  std::vector<nlohmann::json> truth;
  for (const auto& s : shots)
    truth.push_back(render(d, s));

  Run r = run("pose " + d.string() + kCamera + " --json");
  REQUIRE(r.status == 0);
  const auto lines = json_lines(r.out);
  REQUIRE(lines.size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    const nlohmann::json& j = lines[i];
    INFO(j.dump());
    CHECK(j["file"] == (d / (std::string(shots[i].name) + ".pgm")).string());  // name order
    REQUIRE(j["status"] == "ok");
    CHECK_FALSE(j.contains("reason"));
    CHECK(j["detection"]["status"] == "ok");
    CHECK(j["detection"]["markers"].size() == 3);
    const nlohmann::json& p = j["position"]["pattern_m"];
    const nlohmann::json& paper = j["position"]["paper_m"];
    CHECK(distance(p, truth[i]["follower_in_pattern_m"]) < kMaxPositionErrorM);
    CHECK(distance(paper, truth[i]["follower_in_paper_m"]) < kMaxPositionErrorM);
    // The paper's frame is the pattern frame with z negated.
    CHECK(paper[0].get<double>() == p[0].get<double>());
    CHECK(paper[1].get<double>() == p[1].get<double>());
    CHECK(paper[2].get<double>() == -p[2].get<double>());
    CHECK(std::fabs(j["relative_yaw_deg"].get<double>() - shots[i].yaw_deg) < kMaxYawErrorDeg);
    CHECK(j["relative_yaw_rad"].get<double>() ==
          Approx(j["relative_yaw_deg"].get<double>() * M_PI / 180));
    // Every P3P candidate is listed; the selected one is the reported pose.
    REQUIRE(j["candidates"].size() >= 2);
    const int sel = j["selected"].get<int>();
    REQUIRE(sel >= 0);
    REQUIRE(sel < int(j["candidates"].size()));
    const nlohmann::json& c = j["candidates"][size_t(sel)];
    CHECK(c["plausible"] == true);
    CHECK(c["sorted_assignment"] == true);
    CHECK(c["position"]["pattern_m"] == j["position"]["pattern_m"]);
    CHECK(c["reprojection_px"].get<double>() <= 0.5);
    int plausible = 0;
    for (const auto& k : j["candidates"]) {
      CHECK(k["marker_of"].size() == 3);
      plausible += k["plausible"].get<bool>() ? 1 : 0;
    }
    CHECK(plausible == j["plausible_poses"].get<int>());
    // The previous frame's ok pose goes to the estimator, with its continuity figures.
    CHECK(j["previous_pose"] == (i > 0));
    CHECK(c["continuity"].is_null() == (i == 0));
    const auto& t = j["time_ms"];
    CHECK(t["detect"].get<double>() > 0);
    CHECK(t["pose"].get<double>() > 0);
    CHECK(t["total"].get<double>() >=
          t["load"].get<double>() + t["detect"].get<double>() + t["pose"].get<double>() - 1e-9);
  }
  CHECK(r.err.find("4 inputs: 4 ok, 0 ambiguous") != std::string::npos);
  CHECK(r.err.find("median per frame") != std::string::npos);

  // The configuration files given explicitly (the defaults' YAML), the other solvers, the
  // bounding-box centres, detector tracking and no history: the same poses.
  for (const std::string& opts :
       {" --pattern " + kConfig + "/pattern.yaml --extrinsics " + kConfig + "/mount.yaml",
        std::string(" --solver lambda-twist"), std::string(" --solver ding"),
        std::string(" --centre bbox"), std::string(" --track --no-history --rate-hz 30")}) {
    INFO(opts);
    r = run("pose " + d.string() + kCamera + opts + " --json");
    REQUIRE(r.status == 0);
    const auto other = json_lines(r.out);
    REQUIRE(other.size() == 4);
    for (size_t i = 0; i < 4; ++i) {
      REQUIRE(other[i]["status"] == "ok");
      if (opts.find("bbox") != std::string::npos) {
        // Bounding-box centres are quantised to 2 px cells: on the 200-frame sequence of
        // docs/pose.md §9 the error is 4.1 cm median, 13.4 cm worst.
        CHECK(distance(other[i]["position"]["pattern_m"], truth[i]["follower_in_pattern_m"]) <
              0.15);
      } else {
        CHECK(distance(other[i]["position"]["pattern_m"], lines[i]["position"]["pattern_m"]) <
              1e-6);
      }
      if (opts.find("no-history") != std::string::npos) CHECK(other[i]["previous_pose"] == false);
    }
  }

  // Without --json: one readable line per frame.
  r = run("pose " + (d / "f1.pgm").string() + kCamera);
  CHECK(r.status == 0);
  CHECK(r.out.find((d / "f1.pgm").string() + ": ok, pattern (") == 0);
  CHECK(r.out.find(" m, yaw ") != std::string::npos);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
}

TEST_CASE("tandem pose names bad frames and still processes the others", "[pose][cli]") {
  const fs::path d = fresh_dir("bad");
  const nlohmann::json t0 = render(d, {"a_good", 1.6, 0.0, 0.0, 0.0, 21});
  std::ofstream(d / "b_garbage.pgm") << "this is not a PGM";
  const nlohmann::json t1 = render(d, {"c_good", 1.5, -0.05, 0.05, 3.0, 22});
  {
    std::ofstream small(d / "d_small.pgm", std::ios::binary);
    small << "P5\n320 240\n255\n" << std::string(320 * 240, '\x40');
  }
  render(d, {"e_empty", 1.6, 0.0, 0.0, 0.0, 23}, " --no-pattern");
  const fs::path missing = d / "missing.pgm";

  const Run r = run("pose " + d.string() + " " + missing.string() + kCamera + " --json");
  CHECK(r.status == 1);
  const auto lines = json_lines(r.out);
  REQUIRE(lines.size() == 6);  // one line per input, errors included, in order
  CHECK(lines[5]["file"] == missing.string());
  int errors = 0;
  for (const auto& j : lines)
    errors += j.contains("error") ? 1 : 0;
  CHECK(errors == 3);
  const nlohmann::json* a = line_for(lines, d / "a_good.pgm");
  const nlohmann::json* c = line_for(lines, d / "c_good.pgm");
  const nlohmann::json* e = line_for(lines, d / "e_empty.pgm");
  REQUIRE(a != nullptr);
  REQUIRE(c != nullptr);
  REQUIRE(e != nullptr);
  CHECK((*a)["status"] == "ok");
  CHECK((*c)["status"] == "ok");
  CHECK(distance((*a)["position"]["pattern_m"], t0["follower_in_pattern_m"]) < kMaxPositionErrorM);
  CHECK(distance((*c)["position"]["pattern_m"], t1["follower_in_pattern_m"]) < kMaxPositionErrorM);
  // The bad frame between them reset the history.
  CHECK((*c)["previous_pose"] == false);
  // No balls: the detector's status, no position, not an input error.
  CHECK((*e)["status"] == "too_few");
  CHECK((*e)["position"].is_null());
  CHECK((*e)["reason"].get<std::string>().find("markers") != std::string::npos);
  CHECK(r.err.find((d / "b_garbage.pgm").string() + ": not a pgm file (bad signature)") !=
        std::string::npos);
  CHECK(r.err.find((d / "d_small.pgm").string() + ": frame is 320x240, expected 640x480") !=
        std::string::npos);
  CHECK(r.err.find(missing.string() + ": no such file or directory") != std::string::npos);
  CHECK(r.err.find("6 inputs: 2 ok, 0 ambiguous, 0 no solution, 1 without three markers, 3 "
                   "unreadable") != std::string::npos);
  CHECK(r.err.find("3 of 6 inputs could not be processed") != std::string::npos);
}

TEST_CASE("tandem pose: malformed configuration is a usage error before any frame", "[pose][cli]") {
  const fs::path d = fresh_dir("config");
  render(d, {"f", 1.6, 0.0, 0.0, 0.0, 31});
  const std::string frame = (d / "f.pgm").string();
  std::ofstream(d / "bad.yaml") << "image_width: [";
  std::ofstream(d / "short.yaml") << "left: [0.0, -0.11]\n";
  std::ofstream(d / "away.yaml") << "rotation_rpy_deg: [0, 0, 180]\ntranslation_m: [0, 0, 0]\n";
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {" --camera " + (d / "bad.yaml").string(), (d / "bad.yaml").string() + ": malformed YAML"},
      {" --camera " + (d / "none.yaml").string(),
       (d / "none.yaml").string() + ": cannot open for reading"},
      {kCamera + " --pattern " + (d / "short.yaml").string(),
       (d / "short.yaml").string() + ": 'left' must be a list of 3 numbers"},
      {kCamera + " --extrinsics " + (d / "bad.yaml").string(),
       (d / "bad.yaml").string() + ": malformed YAML"},
      {kCamera + " --extrinsics " + (d / "away.yaml").string(),
       (d / "away.yaml").string() + ": pose estimator: the camera does not see the pattern"},
      {kCamera + " --solver p4p", "--solver: expected inscribed-angle, lambda-twist or ding"},
      {kCamera + " --centre middle", "--centre: expected subpixel or bbox"},
      {kCamera + " --rate-hz 0", "--rate-hz must be a positive number"},
      {kCamera + " --bayer XYZW", "--bayer: unknown Bayer phase 'XYZW'"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const Run r = run("pose " + frame + c.args + " --json");
    CHECK(r.status == 2);
    CHECK(r.out.empty());  // no frame was processed
    CHECK(r.err.find("tandem pose: ") == 0);
    CHECK(r.err.find(c.message) != std::string::npos);
  }
}
