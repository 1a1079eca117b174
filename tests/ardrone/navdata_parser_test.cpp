// Navdata parsing: the real AR.Drone 2.0 capture (every value of tests/fixtures/README.md),
// synthesised demo-mode and bootstrap packets, and corrupted input (every single-byte
// change before the checksum is rejected; size-0 and oversized options never hang).
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "tandem/ardrone/navdata_parser.hpp"
#include "tandem/ardrone/navdata_writer.hpp"

using namespace tandem::ardrone;

namespace {
std::vector<uint8_t> read_fixture() {
  std::FILE* f = std::fopen(TANDEM_FIXTURE_DIR "/ardrone2-navdata-full.bin", "rb");
  REQUIRE(f != nullptr);
  std::vector<uint8_t> d(4096);
  d.resize(std::fread(d.data(), 1, d.size(), f));
  std::fclose(f);
  return d;
}

void put16(std::vector<uint8_t>& d, size_t off, uint16_t v) {
  d[off] = static_cast<uint8_t>(v);
  d[off + 1] = static_cast<uint8_t>(v >> 8);
}
void put32(std::vector<uint8_t>& d, size_t off, uint32_t v) {
  for (int i = 0; i < 4; ++i)
    d[off + i] = static_cast<uint8_t>(v >> (8 * i));
}
void fix_checksum(std::vector<uint8_t>& d) {
  put32(d, d.size() - 4, navdata_checksum(d.data(), d.size() - 8));
}
}  // namespace

TEST_CASE("the real AR.Drone 2.0 capture decodes to the published values", "[navdata]") {
  const auto d = read_fixture();
  REQUIRE(d.size() == 2120);
  NavdataPacket p;
  REQUIRE(parse_navdata(d.data(), d.size(), &p) == NavdataError::None);
  CHECK(p.header == 0x55667788u);
  CHECK(p.state == 0x4F8000D0u);
  for (int bit : {4, 6, 7, 23, 24, 25, 26, 27, 30})
    CHECK((p.state >> bit & 1u) == 1u);
  CHECK((p.state & state::kComWatchdog) != 0);
  CHECK((p.state & state::kFlying) == 0);
  CHECK((p.state & state::kNavdataDemo) == 0);  // full navdata
  CHECK(p.sequence == 300711u);
  CHECK(p.vision_defined == 1u);

  const std::vector<std::pair<uint16_t, uint16_t>> expected = {
      {0, 148},  {1, 8},   {2, 52},  {3, 46},   {4, 16},   {5, 12},  {6, 88},   {7, 16},
      {8, 24},   {9, 76},  {10, 56}, {11, 16},  {12, 44},  {13, 92}, {14, 108}, {15, 364},
      {16, 328}, {17, 8},  {18, 40}, {19, 65},  {20, 12},  {21, 18}, {22, 75},  {23, 56},
      {24, 72},  {25, 32}, {26, 8},  {27, 216}, {65535, 8}};
  REQUIRE(p.option_count == expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    CHECK(p.options[i].tag == expected[i].first);
    CHECK(p.options[i].size == expected[i].second);
  }

  REQUIRE(p.has_demo);
  CHECK(p.demo.ctrl_state == 0x00020000u);
  CHECK((p.demo.ctrl_state >> 16) == static_cast<uint32_t>(CtrlMajor::Landed));
  CHECK((p.demo.ctrl_state & 0xFFFF) == 0u);
  CHECK(p.demo.battery_percent == 50u);
  CHECK(p.demo.theta_mdeg == 2974.0f);
  CHECK(p.demo.phi_mdeg == 550.0f);
  CHECK(p.demo.psi_mdeg == 1933.0f);
  CHECK(p.demo.altitude_mm == 0);
  CHECK(p.demo.vx_mm_s == 0.0585307739675045f);
  CHECK(p.demo.vy_mm_s == -0.8817979097366333f);
  CHECK(p.demo.vz_mm_s == 0.0f);

  REQUIRE(p.has_time);
  CHECK(p.time.to_us() == 362979125u);
  CHECK(p.time.to_us() / 1000.0 == Approx(362979.125));

  REQUIRE(p.has_raw_measures);
  CHECK(p.raw_measures.raw_accs[0] == 2040);
  CHECK(p.raw_measures.raw_accs[1] == 2036);
  CHECK(p.raw_measures.raw_accs[2] == 2528);
  CHECK(p.raw_measures.raw_gyros[0] == -23);
  CHECK(p.raw_measures.raw_gyros[1] == 15);
  CHECK(p.raw_measures.raw_gyros[2] == 0);
  CHECK(p.raw_measures.vbat_raw_mv == 11686u);

  CHECK(p.has_phys_measures);
  CHECK(p.has_euler_angles);
  CHECK(p.has_altitude);
  CHECK(p.has_gyros_offsets);
  CHECK(p.has_trims);
  CHECK(p.has_watchdog);
  CHECK(p.has_wifi);

  REQUIRE(p.has_checksum);
  CHECK(p.checksum_stored == 46179u);
  CHECK(p.checksum_computed == 46179u);
  CHECK(navdata_checksum(d.data(), 2112) == 46179u);
}

TEST_CASE("every single-byte change before the checksum option is rejected", "[navdata]") {
  const auto good = read_fixture();
  NavdataPacket p;
  // Several different changes per position: +1, -1, xor 0x80, set to 0.
  for (size_t i = 0; i < good.size() - 8; ++i) {
    for (int k = 0; k < 4; ++k) {
      auto d = good;
      const uint8_t old = d[i];
      d[i] = k == 0   ? static_cast<uint8_t>(old + 1)
             : k == 1 ? static_cast<uint8_t>(old - 1)
             : k == 2 ? static_cast<uint8_t>(old ^ 0x80)
                      : static_cast<uint8_t>(old == 0 ? 0xFF : 0);
      const NavdataError e = parse_navdata(d.data(), d.size(), &p);
      if (e == NavdataError::None) FAIL("accepted a change at byte " << i << " variant " << k);
    }
  }
  // The stored checksum itself.
  auto d = good;
  d[d.size() - 1] ^= 1;
  CHECK(parse_navdata(d.data(), d.size(), &p) == NavdataError::ChecksumMismatch);
}

TEST_CASE("truncated captures are rejected, never read past the end", "[navdata]") {
  const auto good = read_fixture();
  NavdataPacket p;
  for (size_t n = 0; n < good.size(); ++n) {
    std::vector<uint8_t> d(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    CHECK(parse_navdata(d.data(), d.size(), &p) != NavdataError::None);
  }
}

TEST_CASE("synthesised demo-mode packets round-trip through writer and parser", "[navdata]") {
  DemoOption demo;
  demo.ctrl_state = make_ctrl_state(CtrlMajor::Hovering, 0);
  demo.battery_percent = 87;
  demo.theta_mdeg = -1234.5f;
  demo.phi_mdeg = 678.25f;
  demo.psi_mdeg = -179000.0f;
  demo.altitude_mm = 812;
  demo.vx_mm_s = 250.5f;
  demo.vy_mm_s = -12.0f;
  demo.vz_mm_s = 3.0f;
  NavdataWriter w(state::kFlying | state::kNavdataDemo, 42, 1);
  w.demo(demo);
  w.time(TimeOption::from_us(2049ull * 1000000 + 5));
  const auto d = w.finish();
  CHECK(d.size() == 16 + 148 + 8 + 8);
  NavdataPacket p;
  REQUIRE(parse_navdata(d.data(), d.size(), &p) == NavdataError::None);
  CHECK(p.state == (state::kFlying | state::kNavdataDemo));
  CHECK(p.sequence == 42u);
  REQUIRE(p.has_demo);
  CHECK(p.demo.ctrl_state == demo.ctrl_state);
  CHECK(p.demo.battery_percent == 87u);
  CHECK(p.demo.theta_mdeg == demo.theta_mdeg);
  CHECK(p.demo.phi_mdeg == demo.phi_mdeg);
  CHECK(p.demo.psi_mdeg == demo.psi_mdeg);
  CHECK(p.demo.altitude_mm == 812);
  CHECK(p.demo.vx_mm_s == demo.vx_mm_s);
  CHECK(p.demo.vy_mm_s == demo.vy_mm_s);
  CHECK(p.demo.vz_mm_s == demo.vz_mm_s);
  REQUIRE(p.has_time);
  CHECK(p.time.to_us() == 1000005u);  // wrapped at 2048 s
  CHECK_FALSE(p.has_raw_measures);
}

TEST_CASE("bootstrap packets carry only header and checksum", "[navdata]") {
  NavdataWriter w(state::kNavdataBootstrap, 1);
  const auto d = w.finish();
  CHECK(d.size() == 24);
  NavdataPacket p;
  REQUIRE(parse_navdata(d.data(), d.size(), &p) == NavdataError::None);
  CHECK(p.option_count == 1);
  CHECK_FALSE(p.has_demo);
}

TEST_CASE("unknown tags are skipped by their size", "[navdata]") {
  NavdataWriter w(0, 7);
  const uint8_t junk[13] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  w.raw_option(28, junk, sizeof junk);
  w.raw_option(43150, junk, 0);  // an empty unknown option (size 4) is legal
  DemoOption demo;
  demo.battery_percent = 12;
  w.demo(demo);
  const auto d = w.finish();
  NavdataPacket p;
  REQUIRE(parse_navdata(d.data(), d.size(), &p) == NavdataError::None);
  CHECK(p.option_count == 4);
  CHECK(p.options[0].tag == 28);
  CHECK(p.options[0].size == 17);
  CHECK(p.options[1].tag == 43150);
  CHECK(p.has_demo);
  CHECK(p.demo.battery_percent == 12u);
}

TEST_CASE("malformed option sizes are rejected with their cause", "[navdata]") {
  NavdataWriter w(0, 7);
  DemoOption demo;
  w.demo(demo);
  const auto good = w.finish();
  NavdataPacket p;
  struct Case {
    uint16_t size;
    NavdataError expected;
  };
  for (Case c : {Case{0, NavdataError::OptionTooSmall}, Case{1, NavdataError::OptionTooSmall},
                 Case{3, NavdataError::OptionTooSmall}, Case{4, NavdataError::OptionBadSize},
                 Case{147, NavdataError::OptionBadSize}, Case{60000, NavdataError::OptionPastEnd},
                 Case{157, NavdataError::OptionPastEnd}}) {
    auto d = good;
    put16(d, 18, c.size);  // the demo option's size field
    fix_checksum(d);       // so only the structure can fail
    CAPTURE(c.size);
    CHECK(parse_navdata(d.data(), d.size(), &p) == c.expected);
  }
  // Wrong magic, a truncated option header, missing checksum, trailing bytes.
  auto d = good;
  d[0] = 0x87;
  CHECK(parse_navdata(d.data(), d.size(), &p) == NavdataError::BadHeader);
  d = good;
  d.resize(good.size() - 8);
  d.push_back(0);
  d.push_back(0);
  CHECK(parse_navdata(d.data(), d.size(), &p) == NavdataError::OptionTruncated);
  d = good;
  d.resize(good.size() - 8);
  CHECK(parse_navdata(d.data(), d.size(), &p) == NavdataError::NoChecksum);
  d = good;
  d.push_back(0);
  CHECK(parse_navdata(d.data(), d.size(), &p) == NavdataError::TrailingBytes);
  d = good;
  put16(d, d.size() - 6, 4);
  CHECK(parse_navdata(d.data(), d.size(), &p) == NavdataError::ChecksumBadSize);
}

TEST_CASE("random garbage never hangs or crashes the parser", "[navdata]") {
  std::mt19937 rng(20240611);
  NavdataPacket p;
  const auto fixture = read_fixture();
  for (int i = 0; i < 20000; ++i) {
    std::vector<uint8_t> d;
    if (i % 2) {
      d.resize(rng() % 300);
      for (auto& b : d)
        b = static_cast<uint8_t>(rng());
      if (d.size() >= 4) put32(d, 0, kNavdataHeader);
    } else {
      d = fixture;
      for (int k = 0; k < 3; ++k)
        d[rng() % d.size()] = static_cast<uint8_t>(rng());
    }
    (void)parse_navdata(d.data(), d.size(), &p);
  }
  SUCCEED("20000 inputs parsed");
}
