// Image files: PGM, PNG and raw YUYV round trips, and errors that name the file.
#include <zlib.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../support/process.hpp"
#include "tandem/imageio/convert.hpp"
#include "tandem/imageio/frame_file.hpp"
#include "tandem/imageio/image_files.hpp"

using namespace tandem;
using namespace tandem::imageio;

namespace {
std::string tmp(const std::string& name) {
  // One directory per process: ctest runs the test cases concurrently.
  static const test::TempDir dir("imageio");
  return dir.path + "/" + name;
}
void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}
// The message of the ImageError `f` throws, or "" if it does not throw.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const ImageError& e) {
    return e.what();
  }
  return "";
}
std::vector<uint8_t> ramp(size_t n) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i)
    v[i] = uint8_t(i * 7 + 3);
  return v;
}
}  // namespace

TEST_CASE("PGM P5: round trip with comments", "[imageio]") {
  const auto px = ramp(64 * 48);
  const std::string p = tmp("a.pgm");
  write_pgm(p, px.data(), 64, 48, {"tandem render bayer=GBRG seed=3"});
  const Image img = read_pgm(p);
  CHECK(img.width == 64);
  CHECK(img.height == 48);
  CHECK(img.pixels == px);
  REQUIRE(img.comments.size() == 1);
  CHECK(img.comments[0] == "tandem render bayer=GBRG seed=3");
}

TEST_CASE("PGM: malformed files are reported with their name", "[imageio]") {
  const std::string p = tmp("bad.pgm");
  write_bytes(p, "P2\n4 4\n255\n");
  CHECK(error_of([&] { read_pgm(p); }) == p + ": not a binary PGM (P5) file");
  write_bytes(p, "P5\n4 4\n65535\n");
  CHECK(error_of([&] { read_pgm(p); }).find(p + ": PGM maxval 65535 unsupported") == 0);
  write_bytes(p, "P5\n4 4\n255\n0123456789");
  CHECK(error_of([&] { read_pgm(p); }).find(p + ": truncated PGM: 10 data bytes, 16 needed") == 0);
  write_bytes(p, "P5\n4 x\n255\n");
  CHECK(error_of([&] { read_pgm(p); }) == p + ": bad PGM header (height)");
  CHECK(error_of([&] { read_pgm(tmp("missing.pgm")); }) ==
        tmp("missing.pgm") + ": cannot open for reading");
}

TEST_CASE("PNG: grey and colour round trips, garbage is rejected", "[imageio]") {
  const auto grey = ramp(32 * 16), rgb = ramp(32 * 16 * 3);
  write_png(tmp("g.png"), grey.data(), 32, 16, 1);
  write_png(tmp("c.png"), rgb.data(), 32, 16, 3);
  const Image g = read_png(tmp("g.png")), c = read_png(tmp("c.png"));
  CHECK(g.channels == 1);
  CHECK(g.pixels == grey);
  CHECK(c.channels == 3);
  CHECK(c.pixels == rgb);
  write_bytes(tmp("x.png"), "not a png at all");
  CHECK(error_of([&] { read_png(tmp("x.png")); }).find(tmp("x.png") + ": cannot read PNG") == 0);
}

TEST_CASE("raw YUYV: the size must be exact", "[imageio]") {
  const auto b = ramp(16 * 8 * 2);
  write_raw(tmp("f.yuyv"), b.data(), b.size());
  CHECK(read_raw(tmp("f.yuyv"), b.size()) == b);
  CHECK(error_of([&] { read_raw(tmp("f.yuyv"), 640 * 480 * 2); }) ==
        tmp("f.yuyv") + ": 256 bytes, expected 614400");
}

TEST_CASE("load_frame: formats, Bayer phase from the file, size checks", "[imageio]") {
  FrameOptions o;
  o.width = 8;
  o.height = 6;
  const auto px = ramp(8 * 6);
  write_pgm(tmp("p.pgm"), px.data(), 8, 6, {"tandem render bayer=BGGR seed=1"});
  Frame f = load_frame(tmp("p.pgm"), o);
  CHECK(f.format == vision::PixelFormat::BayerBggr);
  CHECK(f.bytes == px);
  CHECK(f.view().stride == 8);
  o.bayer = vision::PixelFormat::BayerGrbg;  // the option wins over the comment
  CHECK(load_frame(tmp("p.pgm"), o).format == vision::PixelFormat::BayerGrbg);
  o.bayer.reset();
  // A colour PNG is re-mosaicked: RGGB keeps R at (0,0), G at (1,0), B at (1,1).
  std::vector<uint8_t> rgb(8 * 6 * 3);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = 200;
    rgb[i + 1] = 100;
    rgb[i + 2] = 50;
  }
  write_png(tmp("c.png"), rgb.data(), 8, 6, 3);
  f = load_frame(tmp("c.png"), o);
  CHECK(f.format == vision::PixelFormat::BayerRggb);
  CHECK(f.bytes[0] == 200);
  CHECK(f.bytes[1] == 100);
  CHECK(f.bytes[8 + 1] == 50);
  // YUYV by extension, sized by the options.
  const auto y = ramp(8 * 6 * 2);
  write_raw(tmp("y.yuyv"), y.data(), y.size());
  f = load_frame(tmp("y.yuyv"), o);
  CHECK(f.format == vision::PixelFormat::Yuyv);
  CHECK(f.view().stride == 16);
  // Errors name the file.
  o.width = 640;
  o.height = 480;
  CHECK(error_of([&] { load_frame(tmp("p.pgm"), o); }) ==
        tmp("p.pgm") + ": frame is 8x6, expected 640x480");
  write_bytes(tmp("t.txt"), "hello");
  CHECK(error_of([&] {
          load_frame(tmp("t.txt"), o);
        }).find(tmp("t.txt") + ": unknown frame format") == 0);
  write_bytes(tmp("z.pgm"), "hello");
  CHECK(error_of([&] { load_frame(tmp("z.pgm"), o); }) ==
        tmp("z.pgm") + ": not a pgm file (bad signature)");
  CHECK(is_frame_file("a/b.PGM"));
  CHECK_FALSE(is_frame_file("a.json"));
}

TEST_CASE("conversions: demosaic of a flat colour, YUYV round trip", "[imageio]") {
  const int w = 8, h = 6;
  std::vector<uint8_t> rgb(size_t(w * h * 3));
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = 180;
    rgb[i + 1] = 90;
    rgb[i + 2] = 30;
  }
  for (auto phase : {vision::PixelFormat::BayerRggb, vision::PixelFormat::BayerGrbg,
                     vision::PixelFormat::BayerGbrg, vision::PixelFormat::BayerBggr}) {
    CHECK(demosaic(mosaic(rgb.data(), w, h, phase).data(), w, h, phase) == rgb);
  }
  const auto back = yuyv_to_rgb(rgb_to_yuyv(rgb.data(), w, h).data(), w, h);
  for (size_t i = 0; i < rgb.size(); ++i)
    CHECK(std::abs(int(back[i]) - int(rgb[i])) <= 2);
}

namespace {
// A valid 1x1 grey PNG whose IHDR is rewritten to claim w x h, grey or RGB (CRC fixed
// up): 69 bytes.
std::string png_claiming(uint32_t w, uint32_t h, bool rgb) {
  const uint8_t px = 0;
  write_png(tmp("one.png"), &px, 1, 1, 1);
  std::ifstream in(tmp("one.png"), std::ios::binary);
  std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(b.size() > 33);
  for (int i = 0; i < 4; ++i) {
    b[size_t(16 + i)] = char(w >> (24 - 8 * i));
    b[size_t(20 + i)] = char(h >> (24 - 8 * i));
  }
  if (rgb) b[25] = 2;  // colour type
  const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(b.data() + 12), 17);
  for (int i = 0; i < 4; ++i)
    b[size_t(29 + i)] = char(crc >> (24 - 8 * i));
  return b;
}
}  // namespace

TEST_CASE("PNG: a header claiming a huge image is refused before allocating", "[imageio][safety]") {
  struct Case {
    uint32_t w, h;
    bool rgb;
    std::string message;
  };
  const Case cases[] = {
      {30000, 30000, false, "larger than 8192 pixels a side"},
      {100000, 100000, false, "larger than 8192 pixels a side"},
      {8192, 8192, false, "truncated PNG ("},  // 64 MiB: within the cap, but not in 69 bytes
      {5000, 5000, true, "would need 71 MiB, more than 64"},
  };
  for (const Case& c : cases) {
    const std::string p = tmp("huge.png");
    write_bytes(p, png_claiming(c.w, c.h, c.rgb));
    const std::string e = error_of([&] { read_png(p); });
    CAPTURE(c.w, c.h, e);
    CHECK(e.find(p + ": ") == 0);
    CHECK(e.find(c.message) != std::string::npos);
    FrameOptions o;
    CHECK(error_of([&] { load_frame(p, o); }).find(c.message) != std::string::npos);
  }
  write_bytes(tmp("huge.pgm"), "P5\n30000 30000\n255\n");
  CHECK(error_of([&] { read_pgm(tmp("huge.pgm")); }).find("larger than 8192 pixels a side") !=
        std::string::npos);
}
