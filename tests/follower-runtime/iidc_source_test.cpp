// The IIDC source through its libdc1394 seam: a fake camera that answers like the
// Firefly MV (Format7 mode 0 up to 752x480, RAW8, a Bayer filter, packets of 4-byte units).
#include <catch2/catch.hpp>

#include "tandem/follower/runtime/iidc_source.hpp"

using namespace tandem::follower::runtime;
using tandem::vision::PixelFormat;

namespace {
struct FakeIidc final : IidcApi {
  struct State {
    std::vector<uint64_t> guids = {0x00b09d01006f1234ull};
    IidcFormat7Info info{752, 480, true, PixelFormat::BayerGbrg, 4, 4095};
    bool has_rate = true;
    double rate_reported = 60;
    int set_w = 0, set_h = 0;
    uint32_t set_packet = 0;
    bool started = false, stopped = false;
    int dequeued = 0, enqueued = 0;
    bool fail_capture = false;
    std::vector<uint8_t> image = std::vector<uint8_t>(640 * 480, 9);
  };
  explicit FakeIidc(State* s) : st(s) {}
  State* st;
  std::vector<uint64_t> cameras() override { return st->guids; }
  bool open(uint64_t, std::string* model) override {
    *model = "Point Grey Research Firefly MV FMVU-03MTC";
    return true;
  }
  bool format7_info(IidcFormat7Info* i) override {
    *i = st->info;
    return true;
  }
  bool set_format7_raw8(int w, int h, uint32_t p) override {
    st->set_w = w, st->set_h = h, st->set_packet = p;
    return true;
  }
  bool set_frame_rate(double, double* actual) override {
    *actual = st->rate_reported;
    return st->has_rate;
  }
  bool start(int) override { return st->started = true; }
  void stop() override { st->stopped = true; }
  int fd() override { return 5; }
  Dequeue dequeue(IidcFrame* f) override {
    if (st->fail_capture) {
      error_ = "Failed to dequeue";
      return Dequeue::Error;
    }
    if (st->dequeued > st->enqueued) return Dequeue::None;  // one frame at a time
    ++st->dequeued;
    *f = {st->image.data(), 640, 480, 640, 0, uint32_t(st->dequeued)};
    return Dequeue::Frame;
  }
  void enqueue() override { ++st->enqueued; }
};
std::string open_error(FakeIidc::State& st, uint64_t guid = 0, CameraRequest r = {}) {
  try {
    IidcSource s(std::make_unique<FakeIidc>(&st), guid, r);
  } catch (const CameraError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("iidc: Format7 RAW8 640x480, packet size for 60 fps, the camera's Bayer phase",
          "[iidc]") {
  FakeIidc::State st;
  {
    IidcSource src(std::make_unique<FakeIidc>(&st), 0, CameraRequest{});
    CHECK(src.format() == PixelFormat::BayerGbrg);
    CHECK(st.set_w == 640);
    CHECK(st.set_h == 480);
    CHECK(st.set_packet == 2304);  // 640 * 480 * 60 / 8000 B per 125 µs cycle
    CHECK(st.started);
    CameraFrame f;
    REQUIRE(src.read(50'000'000, &f) == ReadStatus::Frame);
    CHECK(f.view.format == PixelFormat::BayerGbrg);
    CHECK(f.capture_us == 50'000'000);  // no timestamp from the camera: arrival time
    CHECK(src.read(50'000'000, &f) == ReadStatus::Frame);  // the first one went back first
    CHECK(st.enqueued == 1);
    st.fail_capture = true;
    CHECK(src.read(50'000'000, &f) == ReadStatus::Lost);
    CHECK(src.error().find("capture failed (Failed to dequeue)") != std::string::npos);
  }
  CHECK(st.stopped);
  CHECK(IidcSource::packet_bytes_for(640, 480, 30, 8) == 1152);
  CHECK(IidcSource::packet_bytes_for(640, 480, 61, 100) == 2400);
}

TEST_CASE("iidc: cameras that cannot do it are refused with the reason", "[iidc]") {
  FakeIidc::State st;
  CHECK(open_error(st, 0x1234) ==
        "camera iidc:0000000000001234: no camera with this GUID (found: 00b09d01006f1234)");
  st.info.packet_max = 2048;
  CHECK(open_error(st) ==
        "camera iidc:00b09d01006f1234 (Point Grey Research Firefly MV FMVU-03MTC): cannot do 60 "
        "fps at 640x480 RAW8 (needs 2304-byte packets, the camera allows 2048); ask for less with "
        "iidc:GUID@RATE");
  st.info.packet_max = 4095;
  st.rate_reported = 30;
  CHECK(open_error(st).find("runs at 30.00 fps, 60 requested") != std::string::npos);
  st.has_rate = false;  // no FRAME_RATE feature: the packet size sets the rate
  CHECK(open_error(st).empty());
  st.info.bayer.reset();
  CHECK(open_error(st).find("reports no Bayer colour filter") != std::string::npos);
  st.info.raw8 = false;
  CHECK(open_error(st).find("offers no RAW8") != std::string::npos);
  st.guids.clear();
  CHECK(
      open_error(st) ==
      "camera iidc:(first camera): no IIDC camera found; check the cable and permissions (dmesg)");
  try {
    IidcSource s(nullptr, 0, CameraRequest{});
    FAIL("no exception");
  } catch (const CameraError& e) {
    CHECK(std::string(e.what()).find("built without libdc1394") != std::string::npos);
  }
}
