// tandem render / detect / calibrate-color end to end, including bad inputs: each bad
// file is named, the others are still processed, and the exit status says so.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using Run = tandem::test::CliRun;
using tandem::test::json_lines;

const tandem::test::CliSandbox& sandbox() {
  static const tandem::test::CliSandbox box(TANDEM_BIN, "vision-cli");
  return box;
}
Run run(const std::string& args) {
  return sandbox().run(args);
}
fs::path fresh_dir(const std::string& name) {
  return sandbox().fresh_dir(name);
}

}  // namespace

TEST_CASE("render writes a raw Bayer PGM, a PNG and ground truth, detect finds the balls",
          "[vision]") {
  const fs::path d = fresh_dir("render");
  const std::string f = (d / "f.pgm").string();
  Run r = run("render --pose 1.6,0.03,0 --yaw 3 --seed 3 --out " + f + " --png " +
              (d / "f.png").string() + " --raw-view");
  REQUIRE(r.status == 0);
  CHECK(fs::file_size(f) > 640u * 480u);
  CHECK(fs::exists(d / "f.png"));
  std::ifstream tj(d / "f.json");
  const nlohmann::json truth = nlohmann::json::parse(tj);
  CHECK(truth["balls"].size() == 3);
  CHECK(truth["format"] == "RGGB");
  CHECK(truth["pose"]["follower_in_pattern_m"][1].get<double>() == Approx(0.03));

  r = run("detect " + f + " --json");
  REQUIRE(r.status == 0);
  const auto lines = json_lines(r.out);
  REQUIRE(lines.size() == 1);
  const auto& j = lines[0];
  CHECK(j["status"] == "ok");
  CHECK(j["file"] == f);
  CHECK(j["time_ms"].get<double>() > 0);
  REQUIRE(j["markers"].size() == 3);
  for (const auto& m : j["markers"]) {
    double best = 1e9;
    for (const auto& b : truth["balls"]) {
      best = std::min(
          best, std::hypot(m["x_px"].get<double>() - b["exposure_centroid_px"][0].get<double>(),
                           m["y_px"].get<double>() - b["exposure_centroid_px"][1].get<double>()));
    }
    CHECK(best < 1.0);
  }
  // The PNG (a colour image) goes through the same detector after re-mosaicking.
  r = run("detect " + (d / "f.png").string() + " --json");
  CHECK(r.status == 0);
  CHECK(json_lines(r.out)[0]["status"] == "ok");
}

TEST_CASE("detect over a directory: bad frames are named, the rest is processed", "[vision]") {
  const fs::path d = fresh_dir("dir");
  for (int i = 0; i < 3; ++i) {
    REQUIRE(run("render --seed " + std::to_string(10 + i) + " --out " +
                (d / ("f" + std::to_string(i) + ".pgm")).string())
                .status == 0);
  }
  std::ofstream(d / "garbage.pgm") << "this is not a PGM";
  {
    std::ofstream small(d / "small.pgm", std::ios::binary);
    small << "P5\n320 240\n255\n" << std::string(320 * 240, '\x40');
  }
  Run r = run("detect " + d.string() + " --json --track");
  CHECK(r.status == 1);
  const auto lines = json_lines(r.out);
  REQUIRE(lines.size() == 5);  // one line per frame, errors included, in name order
  int ok = 0, errors = 0;
  for (const auto& j : lines) {
    if (j.contains("error")) {
      ++errors;
    } else if (j["status"] == "ok") {
      ++ok;
    }
  }
  CHECK(ok == 3);
  CHECK(errors == 2);
  CHECK(r.err.find((d / "garbage.pgm").string() + ": not a pgm file (bad signature)") !=
        std::string::npos);
  CHECK(r.err.find((d / "small.pgm").string() + ": frame is 320x240, expected 640x480") !=
        std::string::npos);
  CHECK(r.err.find("2 of 5 inputs could not be processed") != std::string::npos);
  // A missing input and a bad LUT.
  r = run("detect " + (d / "nope.pgm").string());
  CHECK(r.status == 1);
  CHECK(r.err.find((d / "nope.pgm").string() + ": no such file or directory") != std::string::npos);
  std::ofstream(d / "bad.lut") << "nonsense";
  r = run("detect " + (d / "f0.pgm").string() + " --lut " + (d / "bad.lut").string());
  CHECK(r.status != 0);
  CHECK(r.err.find((d / "bad.lut").string() + ": not a lut.bin file") != std::string::npos);
}

TEST_CASE("YUYV frames render and detect", "[vision]") {
  const fs::path d = fresh_dir("yuyv");
  REQUIRE(run("render --format YUYV --seed 4 --out " + (d / "f.yuyv").string()).status == 0);
  CHECK(fs::file_size(d / "f.yuyv") == 640u * 480u * 2u);
  const Run r = run("detect " + (d / "f.yuyv").string() + " --json");
  CHECK(r.status == 0);
  CHECK(json_lines(r.out)[0]["status"] == "ok");
  CHECK(json_lines(r.out)[0]["format"] == "YUYV");
}

TEST_CASE("calibrate-color from labelled frames gives a LUT that detects", "[vision]") {
  const fs::path d = fresh_dir("calib");
  std::string frames;
  for (int i = 0; i < 6; ++i) {
    const std::string f = (d / ("c" + std::to_string(i) + ".pgm")).string();
    REQUIRE(run("render --seed " + std::to_string(30 + i) + " --pose " +
                std::to_string(1.0 + 0.3 * i) + ",0,0 --out " + f)
                .status == 0);
    frames += " " + f;
  }
  const std::string lut = (d / "lut.bin").string();
  Run r = run("calibrate-color" + frames + " " + (d / "missing.pgm").string() + " --out " + lut);
  CHECK(r.status == 1);  // one input was missing ...
  CHECK(r.err.find((d / "missing.pgm").string() + ": no such file or directory") !=
        std::string::npos);
  CHECK(fs::file_size(lut) == 32800u);  // ... the LUT was still built from the others
  CHECK(r.out.find("from 6 frames") != std::string::npos);
  REQUIRE(run("render --seed 99 --pose 1.4,0,0 --out " + (d / "test.pgm").string()).status == 0);
  r = run("detect " + (d / "test.pgm").string() + " --json --lut " + lut);
  CHECK(r.status == 0);
  CHECK(json_lines(r.out)[0]["status"] == "ok");
  // Automatic labels (no JSON beside the frame) work too.
  fs::remove(d / "test.json");
  r = run("calibrate-color " + (d / "test.pgm").string() + " --labels auto --out " +
          (d / "auto.bin").string());
  CHECK(r.status == 0);
  CHECK(fs::exists(d / "auto.bin"));
}

TEST_CASE("render: malformed YAML and bad options are reported", "[vision]") {
  const fs::path d = fresh_dir("yaml");
  std::ofstream(d / "bad.yaml") << "image_width: [";
  Run r = run("render --camera " + (d / "bad.yaml").string() + " --out " + (d / "x.pgm").string());
  CHECK(r.status == 2);  // a usage error
  CHECK(r.err.find((d / "bad.yaml").string() + ": malformed YAML") != std::string::npos);
  r = run("render --format XYZW --out " + (d / "x.pgm").string());
  CHECK(r.status == 2);  // a usage error
  CHECK(r.err.find("unknown format 'XYZW'") != std::string::npos);
  r = run("detect " + (d / "x.pgm").string() + " --size 640by480");
  CHECK(r.status == 2);  // a usage error
  CHECK(r.err.find("--size expects WIDTHxHEIGHT") != std::string::npos);
}

TEST_CASE("render --png is upright by default, --out x.png is a real PNG and YUYV is refused",
          "[vision]") {
  const fs::path d = fresh_dir("png");
  const std::string f = (d / "m.png").string(), v = (d / "view.png").string();
  REQUIRE(run("render --seed 4 --out " + f + " --png " + v).status == 0);
  // PNG signature, and the view is 480 wide and 640 tall (the 90-degree mount undone).
  std::ifstream in(v, std::ios::binary);
  unsigned char head[24] = {};
  in.read(reinterpret_cast<char*>(head), 24);
  CHECK(head[1] == 'P');
  CHECK(head[2] == 'N');
  CHECK(((head[16] << 24) | (head[17] << 16) | (head[18] << 8) | head[19]) == 480);
  CHECK(((head[20] << 24) | (head[21] << 16) | (head[22] << 8) | head[23]) == 640);
  // The grey mosaic PNG goes back through detect.
  Run r = run("detect " + f + " --bayer RGGB --json");
  CHECK(r.status == 0);
  CHECK(json_lines(r.out)[0]["status"] == "ok");
  r = run("render --format YUYV --out " + (d / "y.png").string());
  CHECK(r.status == 2);
  CHECK(r.err.find("y.png") != std::string::npos);
}

TEST_CASE("detect --report counts frames against FRAME.json and --annotate writes pictures",
          "[vision]") {
  const fs::path d = fresh_dir("report");
  REQUIRE(run("render --seed 5 --out " + (d / "a.pgm").string()).status == 0);
  REQUIRE(run("render --seed 6 --no-pattern --out " + (d / "b.pgm").string()).status == 0);
  const fs::path pics = fresh_dir("report-pics");
  Run r = run("detect " + d.string() + " --report --annotate " + pics.string());
  REQUIRE(r.status == 0);
  CHECK(r.out.find("a.pgm: ok") != std::string::npos);
  CHECK(r.out.find("truth: found") != std::string::npos);
  CHECK(r.out.find("truth: correct_reject") != std::string::npos);
  CHECK(r.out.find("1 of 1 frames with the pattern found (100.00 %") != std::string::npos);
  CHECK(r.out.find("0 of 1 frames without it claimed") != std::string::npos);
  CHECK(fs::file_size(pics / "a.png") > 10000u);
  CHECK(fs::exists(pics / "b.png"));
  r = run("detect " + d.string() + " --report --json");
  const auto lines = json_lines(r.out);
  REQUIRE(lines.size() == 3);
  CHECK(lines[2]["report"]["found"] == 1);
  CHECK(lines[2]["report"]["detection_rate"].get<double>() == Approx(1.0));
  CHECK(
      run("detect " + d.string() + " --annotate " + pics.string() + " --white-balance x").status ==
      2);
}

TEST_CASE("render --sequence: one truth file per frame, never over another render's", "[vision]") {
  const fs::path d = fresh_dir("seq");
  Run r = run("render --sequence approach --rate-hz 2 --out " + d.string());
  REQUIRE(r.status == 0);
  for (const char* n : {"f0000", "f0005"}) {
    CHECK(fs::exists(d / (std::string(n) + ".pgm")));
    CHECK(fs::exists(d / (std::string(n) + ".json")));
  }
  CHECK_FALSE(fs::exists(d / "f0006.pgm"));
  std::ifstream tj(d / "f0005.json");
  const nlohmann::json truth = nlohmann::json::parse(tj);
  CHECK(truth["pose"]["follower_in_pattern_m"][0].get<double>() == Approx(1.25).margin(1e-6));
  r = run("render --sequence approach --rate-hz 2 --out " + d.string());
  CHECK(r.status == 2);
  CHECK(r.err.find("already exists") != std::string::npos);
  CHECK(run("render --sequence approach --rate-hz 2 --overwrite --out " + d.string()).status == 0);
  CHECK(run("render --sequence nowhere.csv --out " + d.string()).status == 2);
  // pose --truth: the RMSE table against the truth beside the frames.
  r = run("pose " + d.string() + " --camera " + std::string(TANDEM_CONFIG_DIR) +
          "/camera_info.yaml --truth");
  CHECK(r.status == 0);
  CHECK(r.out.find("pose against truth: ") != std::string::npos);
  CHECK(r.out.find(" frames compared") != std::string::npos);
  CHECK(r.out.find("x (cm)") != std::string::npos);
}

TEST_CASE("detect and calibrate-color --pattern: the detector for the marker given", "[vision]") {
  const fs::path d = fresh_dir("pattern");
  // 30 mm balls, the outer ones 32 cm apart: beyond the paper triangle's spread limit.
  std::ofstream(d / "big.yaml") << "left: [0.0, -0.16, 0.0]\nmiddle: [0.12, 0.0, 0.0]\n"
                                   "right: [0.0, 0.16, 0.0]\nball_radius_m: 0.015\n";
  const std::string f = (d / "f.pgm").string(), big = (d / "big.yaml").string();
  REQUIRE(
      run("render --pose 1.2,0.02,0 --yaw 2 --seed 5 --pattern " + big + " --out " + f).status ==
      0);
  Run r = run("detect " + f + " --json");
  REQUIRE(r.status == 0);
  CHECK(json_lines(r.out)[0]["status"] == "too_few");
  r = run("detect " + f + " --json --pattern " + big);
  REQUIRE(r.status == 0);
  CHECK(json_lines(r.out)[0]["status"] == "ok");
  r = run("calibrate-color " + f + " --labels auto --pattern " + big + " --out " +
          (d / "lut.bin").string());
  CHECK(r.status == 0);
  CHECK(fs::exists(d / "lut.bin"));
  // A marker the detector does not model, and a camera whose size disagrees with --size.
  std::ofstream(d / "up.yaml") << "left: [0.0, -0.11, 0.0]\nmiddle: [0.0, 0.0, 0.10]\n"
                                  "right: [0.0, 0.11, 0.0]\n";
  r = run("detect " + f + " --pattern " + (d / "up.yaml").string());
  CHECK(r.status == 2);
  CHECK(r.err.find("the detector needs the middle ball on the pattern's x axis") !=
        std::string::npos);
  std::ofstream(d / "cam.yaml") << "image_width: 320\nimage_height: 240\ncamera_matrix:\n"
                                   "  rows: 3\n  cols: 3\n  data: [300, 0, 160, 0, 300, 120, 0, "
                                   "0, 1]\n";
  r = run("detect " + f + " --size 640x480 --camera " + (d / "cam.yaml").string());
  CHECK(r.status == 2);
  CHECK(r.err.find("disagrees with") != std::string::npos);
}
