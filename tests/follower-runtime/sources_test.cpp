// Replay directories and frame files, the simulation socket with the host-side writer,
// and --camera URIs: frames, timestamps, and the errors of bad input.
#include <pty.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <thread>

#include "../support/process.hpp"
#include "tandem/follower/runtime/camera_uri.hpp"
#include "tandem/follower/runtime/replay_source.hpp"
#include "tandem/follower/runtime/sim_source.hpp"
#include "tandem/sim/sim_frame_writer.hpp"

using namespace tandem::follower::runtime;
using tandem::test::TempDir;
using tandem::vision::PixelFormat;

namespace {
void write_pgm(const std::string& path, int w, int h, uint8_t value, const char* bayer = "GBRG") {
  std::ofstream f(path, std::ios::binary);
  f << "P5\n# tandem bayer=" << bayer << "\n" << w << " " << h << "\n255\n";
  const std::string px(size_t(w) * size_t(h), char(value));
  f << px;
}
std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const CameraError& e) {
    return e.what();
  }
  return "";
}
CameraRequest small() {
  CameraRequest r;
  r.width = 8;
  r.height = 4;
  return r;
}
}  // namespace

TEST_CASE("replay: frames in name order at the given rate, stamped with their slot", "[replay]") {
  TempDir dir("replay");
  write_pgm(dir.path + "/f002.pgm", 8, 4, 2);
  write_pgm(dir.path + "/f001.pgm", 8, 4, 1);
  {
    std::ofstream(dir.path + "/f003.yuyv", std::ios::binary) << std::string(64, char(3));
    std::ofstream(dir.path + "/notes.txt") << "not a frame";
  }
  ReplaySource src(dir.path, 50, small(), 1'000'000);
  CHECK(src.frame_count() == 3);
  CameraFrame f;
  CHECK(src.next_due_us() == 1'000'000);
  REQUIRE(src.read(1'000'000, &f) == ReadStatus::Frame);
  CHECK(f.view.data[0] == 1);
  CHECK(f.view.format == PixelFormat::BayerGbrg);  // from the PGM comment
  CHECK(f.capture_us == 1'000'000);
  CHECK(src.read(1'019'999, &f) == ReadStatus::NotYet);
  CHECK(src.next_due_us() == 1'020'000);
  REQUIRE(src.read(1'030'000, &f) == ReadStatus::Frame);
  CHECK(f.capture_us == 1'020'000);  // its slot, not when the program got to it
  REQUIRE(src.read(1'040'000, &f) == ReadStatus::Frame);
  CHECK(f.view.format == PixelFormat::Yuyv);
  CHECK(f.view.stride == 16);
  CHECK(src.read(1'060'000, &f) == ReadStatus::Finished);
}

TEST_CASE("replay: as fast as possible without a rate", "[replay]") {
  TempDir dir("replay");
  for (int i = 0; i < 5; ++i)
    write_pgm(dir.path + "/f" + std::to_string(i) + ".pgm", 8, 4, uint8_t(i));
  ReplaySource src(dir.path, 0, small(), 0);
  CameraFrame f;
  for (int i = 0; i < 5; ++i) {
    REQUIRE(src.read(77, &f) == ReadStatus::Frame);
    CHECK(f.capture_us == 77);
  }
  CHECK(src.read(77, &f) == ReadStatus::Finished);
}

TEST_CASE("replay: bad directories and frames give one-line errors", "[replay]") {
  TempDir dir("replay");
  CHECK(error_of([&] { ReplaySource(dir.path + "/nope", 0, small(), 0); }) ==
        "camera replay:" + dir.path + "/nope: not a directory; give a directory of .pgm, .png or " +
            ".yuyv frames");
  CHECK(error_of([&] { ReplaySource(dir.path, 0, small(), 0); }) ==
        "camera replay:" + dir.path + ": no .pgm, .png or .yuyv frames in it");
  write_pgm(dir.path + "/a.pgm", 16, 4, 0);
  CHECK(error_of([&] { ReplaySource(dir.path, 0, small(), 0); }) ==
        "replay frame " + dir.path + "/a.pgm: 16x4, expected 8x4");
  write_pgm(dir.path + "/a.pgm", 8, 4, 0);
  std::ofstream(dir.path + "/b.pgm") << "P6\n8 4\n255\n";
  std::ofstream(dir.path + "/c.png") << "not a png";
  ReplaySource src(dir.path, 0, small(), 0);
  CameraFrame f;
  REQUIRE(src.read(0, &f) == ReadStatus::Frame);
  CHECK(src.read(0, &f) == ReadStatus::Lost);  // a broken file mid-run: the failsafe path
  CHECK(src.error() == "replay frame " + dir.path + "/b.pgm: not a binary PGM (P5) file");
}

TEST_CASE("camera URIs: the four kinds, rates, formats and their errors", "[uri]") {
  CameraUri u = parse_camera_uri("v4l2:/dev/video0@30?format=yuyv");
  CHECK(u.kind == CameraKind::V4l2);
  CHECK(u.target == "/dev/video0");
  CHECK(*u.rate_hz == 30);
  CHECK(*u.format == PixelFormat::Yuyv);
  u = parse_camera_uri("iidc:00b09d0100a1b2c3@60");
  CHECK(u.kind == CameraKind::Iidc);
  CHECK(u.guid == 0x00b09d0100a1b2c3ull);
  CHECK(parse_camera_uri("iidc:").guid == 0);
  u = parse_camera_uri("replay:/data/run@1@60");
  CHECK(u.target == "/data/run@1");
  CHECK(*u.rate_hz == 60);
  CHECK_FALSE(parse_camera_uri("replay:frames").rate_hz);
  CHECK(parse_camera_uri("sim:/tmp/x@y.sock").target == "/tmp/x@y.sock");
  const std::string forms =
      "; use v4l2:/dev/videoN[@RATE], iidc:[GUID][@RATE], replay:DIR[@RATE] or sim:SOCKET";
  CHECK(error_of([] { parse_camera_uri("usb:0"); }) ==
        "--camera 'usb:0': unknown camera type 'usb'" + forms);
  CHECK(error_of([] { parse_camera_uri("/dev/video0"); }) ==
        "--camera '/dev/video0': no scheme" + forms);
  CHECK(error_of([] { parse_camera_uri("replay:d@fast"); }) ==
        "--camera 'replay:d@fast': rate 'fast' is not in (0, 1000] fps" + forms);
  CHECK(error_of([] {
          parse_camera_uri("v4l2:/dev/video0?format=MJPG");
        }).find("unknown format 'MJPG'") != std::string::npos);
  CHECK(error_of([] { parse_camera_uri("iidc:xyz"); }).find("GUID 'xyz' is not a hexadecimal") !=
        std::string::npos);
  CHECK(error_of([] { parse_camera_uri("replay:"); }).find("no device, directory or path") !=
        std::string::npos);
  CHECK(error_of([] { open_camera(parse_camera_uri("v4l2:/nonexistent/video9"), {}, 0); }) ==
        "camera /nonexistent/video9: cannot open (No such file or directory); is the camera "
        "plugged in? (ls /dev/video*)");
  CHECK(error_of([] {
          open_camera(parse_camera_uri("v4l2:/dev/null"), {}, 0);
        }).find("camera /dev/null: not a V4L2 device") == 0);
}

TEST_CASE("sim: frames from the writer process side arrive whole with their stamps", "[sim]") {
  TempDir dir("sim");
  const std::string path = dir.path + "/camera.sock";
  SimSource src(path, small());
  CameraFrame f;
  CHECK(src.read(5, &f) == ReadStatus::NotYet);
  std::vector<uint8_t> px(32);
  std::thread writer([&] {
    tandem::sim::SimFrameWriter w(path, 5);
    for (int i = 0; i < 20; ++i) {
      for (size_t k = 0; k < px.size(); ++k)
        px[k] = uint8_t(i + int(k));
      REQUIRE(
          w.write({px.data(), 8, 4, 8, PixelFormat::BayerBggr}, i == 3 ? 0 : 1000u + uint64_t(i)));
    }
  });
  int got = 0;
  const bool ok = tandem::test::wait_until(
      [&] {
        for (;;) {
          const ReadStatus s = src.read(999, &f);
          if (s != ReadStatus::Frame) return s == ReadStatus::Finished;
          CHECK(f.sequence == uint32_t(got));
          CHECK(f.view.data[31] == uint8_t(got + 31));
          CHECK(f.view.format == PixelFormat::BayerBggr);
          CHECK(f.capture_us == (got == 3 ? 999u : 1000u + uint64_t(got)));
          ++got;
        }
      },
      10);
  writer.join();
  CHECK(ok);
  CHECK(got == 20);
}

TEST_CASE("sim: a malformed stream or a wrong frame size makes the source Lost", "[sim]") {
  TempDir dir("sim");
  const std::string path = dir.path + "/camera.sock";
  SimSource src(path, small());
  CameraFrame f;
  {
    std::vector<uint8_t> px(64 * 4);
    tandem::sim::SimFrameWriter w(path, 5);
    REQUIRE(w.write({px.data(), 64, 4, 64, PixelFormat::BayerRggb}, 1));
  }
  CHECK(tandem::test::wait_until([&] { return src.read(0, &f) == ReadStatus::Lost; }, 5));
  CHECK(src.error() == "camera sim:" + path + ": frame of 64x4, 8x4 expected");
  uint8_t head[kSimFrameHeaderBytes] = {'T', 'D', 'M', 'X'};
  SimFrameHeader h;
  CHECK(decode_sim_frame_header(head, &h) == "bad magic (not TDMF)");
  h.width = 8, h.height = 4, h.payload_bytes = 31;
  encode_sim_frame_header(h, head);
  CHECK(decode_sim_frame_header(head, &h) == "payload of 31 bytes, 32 expected");
  CHECK(error_of([&] { SimSource(std::string(200, 'x'), small()); }).find("longer than") !=
        std::string::npos);
  CHECK_THROWS_WITH(tandem::sim::SimFrameWriter(dir.path + "/nobody.sock", 0.05),
                    Catch::Contains("is the follower running with --camera sim:"));
}
