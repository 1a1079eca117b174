// The V4L2 source against a fake device with the kernel's semantics (fake_v4l2_device.hpp):
// negotiation of format, size and rate, the mmap buffer cycle, bad frames, unplugging.
#include <catch2/catch.hpp>

#include "fake_v4l2_device.hpp"
#include "tandem/follower/runtime/v4l2_source.hpp"

using namespace tandem::follower::runtime;
using tandem::test::FakeV4l2Device;
using tandem::vision::PixelFormat;

namespace {
V4l2Options options_for(const FakeV4l2Device& dev) {
  V4l2Options o;
  o.device = dev.path;
  return o;
}
std::string open_error(FakeV4l2Device& dev, V4l2Options o = {}, CameraRequest r = {}) {
  if (o.device == "/dev/video0") o.device = dev.path;
  try {
    V4l2Source s(dev, o, r);
  } catch (const CameraError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("v4l2: negotiates 640x480 at 60 fps in the camera's Bayer format", "[v4l2]") {
  FakeV4l2Device dev;
  V4l2Source src(dev, options_for(dev), CameraRequest{});
  CHECK(src.format() == PixelFormat::BayerGrbg);  // Bayer before YUYV
  CHECK(dev.pix.width == 640);
  CHECK(dev.pix.height == 480);
  CHECK(dev.cur_fps == 60);
  CHECK(src.rate_hz() == Approx(60));
  CHECK(src.buffer_count() == 4);
  CHECK(dev.streaming);
  CHECK(dev.queued_count() == 4);  // every buffer handed to the driver
  CHECK(src.describe() == "v4l2 /dev/video7 GRBG 640x480 @ 60.00 fps, 4 mmap buffers");
}

TEST_CASE("v4l2: YUYV when asked for, or when the camera has no Bayer format", "[v4l2]") {
  FakeV4l2Device dev;
  V4l2Options o = options_for(dev);
  o.format = PixelFormat::Yuyv;
  {
    V4l2Source src(dev, o, CameraRequest{});
    CHECK(src.format() == PixelFormat::Yuyv);
    CHECK(src.stride() == 1280);
  }
  dev.formats = {V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_YUYV};
  V4l2Source src(dev, options_for(dev), CameraRequest{});
  CHECK(src.format() == PixelFormat::Yuyv);
}

TEST_CASE("v4l2: negotiation failures name the device and what it offers", "[v4l2]") {
  FakeV4l2Device dev;
  V4l2Options o;
  o.device = "/dev/video3";
  CHECK(open_error(dev, o) ==
        "camera /dev/video3: cannot open (No such file or directory); is the camera plugged in? "
        "(ls /dev/video*)");

  dev.formats = {V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_RGB24};
  CHECK(open_error(dev) ==
        "camera /dev/video7: offers no raw 8-bit Bayer or YUYV format (it offers: MJPG, RGB3); "
        "use a raw Bayer or YUYV camera");
  dev.formats = {V4L2_PIX_FMT_YUYV};
  V4l2Options bggr;
  bggr.device = dev.path;
  bggr.format = PixelFormat::BayerBggr;
  CHECK(open_error(dev, bggr) ==
        "camera /dev/video7: does not offer BA81 (it offers: YUYV); drop ?format= or pick one of "
        "those");

  dev.sizes = {{320, 240}, {1280, 960}};
  CHECK(open_error(dev) ==
        "camera /dev/video7: cannot do 640x480 in YUYV (nearest: 320x240); use a camera that can");
  dev.sizes = {{640, 480}};
  dev.fps = {15, 30};
  CHECK(open_error(dev) ==
        "camera /dev/video7: cannot do 60 fps at 640x480 YUYV (driver set 30.00 fps); ask for "
        "that rate with v4l2:DEV@RATE or use a faster camera");
  CameraRequest at30;
  at30.rate_hz = 30;
  CHECK(open_error(dev, {}, at30).empty());
  dev.timeperframe = false;
  CHECK(open_error(dev).find("cannot set a frame rate") != std::string::npos);

  dev.timeperframe = true;
  dev.fps = {60};
  dev.max_buffers = 1;
  CHECK(open_error(dev) == "camera /dev/video7: gave 1 buffer(s); 2 or more needed");
  dev.max_buffers = 8;
  dev.caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_READWRITE;
  CHECK(open_error(dev) == "camera /dev/video7: does not support mmap streaming");
  dev.caps = V4L2_CAP_VIDEO_OUTPUT | V4L2_CAP_STREAMING;
  CHECK(open_error(dev) == "camera /dev/video7: is not a video capture device");
  // Every failed open released what it had taken.
  CHECK(dev.closes == 9);  // every open that got past open()
  for (const auto& b : dev.bufs)
    CHECK_FALSE(b.mapped);
}

TEST_CASE("v4l2: frames cycle through the mmap buffers with their timestamps", "[v4l2]") {
  FakeV4l2Device dev;
  dev.row_padding = 64;  // bytesperline 704: the view must carry the stride
  V4l2Source src(dev, options_for(dev), CameraRequest{});
  CameraFrame f;
  CHECK(src.read(1000, &f) == ReadStatus::NotYet);
  for (int i = 0; i < 10; ++i) {
    REQUIRE(dev.produce(uint8_t(i), 5'000'000 + uint64_t(i) * 16'667));
    REQUIRE(src.read(9'000'000, &f) == ReadStatus::Frame);
    CHECK(f.view.data[0] == uint8_t(i));
    CHECK(f.view.data[703 + 479 * 704] == uint8_t(i));
    CHECK(f.view.stride == 704);
    CHECK(f.view.width == 640);
    CHECK(f.view.format == PixelFormat::BayerGrbg);
    CHECK(f.capture_us == 5'000'000 + uint64_t(i) * 16'667);
    CHECK(f.sequence == uint32_t(i));
    // The frame being looked at stays the program's; the rest are back with the driver.
    CHECK(dev.queued_count() == 3);
  }
  CHECK(src.read(9'000'000, &f) == ReadStatus::NotYet);
  CHECK(dev.queued_count() == 4);
  CHECK(dev.dropped == 0);
}

TEST_CASE("v4l2: corrupted and short buffers are skipped and requeued", "[v4l2]") {
  FakeV4l2Device dev;
  V4l2Source src(dev, options_for(dev), CameraRequest{});
  CameraFrame f;
  dev.produce(1, 100, /*error=*/true);
  dev.produce(2, 200, false, /*short_by=*/10);
  dev.produce(3, 300);
  REQUIRE(src.read(1000, &f) == ReadStatus::Frame);
  CHECK(f.view.data[0] == 3);
  CHECK(src.skipped() == 2);
  CHECK(dev.queued_count() == 3);
}

TEST_CASE("v4l2: an unplugged camera is Lost, not a crash, and the source still closes", "[v4l2]") {
  FakeV4l2Device dev;
  {
    V4l2Source src(dev, options_for(dev), CameraRequest{});
    CameraFrame f;
    dev.produce(1, 100);
    REQUIRE(src.read(1000, &f) == ReadStatus::Frame);
    dev.unplugged = true;
    CHECK(src.read(2000, &f) == ReadStatus::Lost);
    CHECK(src.error() == "camera /dev/video7: capture failed (No such device)");
    CHECK(src.read(3000, &f) == ReadStatus::Lost);
  }
  CHECK(dev.closes == 1);
  CHECK(dev.munmaps == 4);
}
