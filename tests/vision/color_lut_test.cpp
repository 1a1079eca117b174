// Colour model, LUT bins, lut.bin format, YUYV table, calibration from samples.
#include <catch2/catch.hpp>

#include "tandem/vision/color_calibration.hpp"
#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/yuv.hpp"

using namespace tandem::vision;

TEST_CASE("companded bins: monotonic, 1-2 DN wide in the dark, every bin used", "[vision]") {
  for (int v = 1; v < 256; ++v)
    CHECK(ColorLut::kBin[size_t(v)] >= ColorLut::kBin[size_t(v - 1)]);
  CHECK(ColorLut::kBin[0] == 0);
  CHECK(ColorLut::kBin[255] == 31);
  CHECK(ColorLut::kBin[16] == 8);
  CHECK(ColorLut::kBin[20] == 8);  // 2 sqrt(20) = 8.9
  for (int v = 0; v < 256; ++v)    // the bin of a mean from the sum of two values
    CHECK(ColorLut::kBinSum[size_t(2 * v)] == ColorLut::kBin[size_t(v)]);
  CHECK(ColorLut::kChromaBin[128] == 16);
  CHECK(ColorLut::kChromaBin[127] == 15);
  CHECK(ColorLut::kChromaBin[0] == 0);
  CHECK(ColorLut::kChromaBin[255] == 31);
  for (int b = 0; b < 32; ++b)
    CHECK(ColorLut::kBin[size_t(ColorLut::bin_value(b) + 0.5)] <= b + 1);
}

TEST_CASE("the default colour model: the balls' orange in, its neighbours out", "[vision]") {
  const ColorLut lut = ColorLut::from_model(ColorModel{});
  // Camera RGB (8-bit) of the renderer's ball under nominal light, lit and shaded.
  CHECK(lut.contains(121, 68, 9));
  CHECK(lut.contains(55, 31, 5));
  CHECK(lut.contains(22, 13, 3));
  // Red (hue 3 deg), red-orange (15), yellow (66), brown (51), grey, white, too dark.
  CHECK_FALSE(lut.contains(120, 14, 8));
  CHECK_FALSE(lut.contains(130, 36, 6));
  CHECK_FALSE(lut.contains(130, 150, 10));
  CHECK_FALSE(lut.contains(60, 55, 14));
  CHECK_FALSE(lut.contains(100, 100, 100));
  CHECK_FALSE(lut.contains(250, 250, 250));
  CHECK_FALSE(lut.contains(8, 4, 1));
  CHECK(lut.count() > 100);
}

TEST_CASE("lut.bin: round trip and every malformation named", "[vision]") {
  const ColorLut lut = ColorLut::from_model(ColorModel{});
  std::vector<uint8_t> b = encode_lut(lut);
  REQUIRE(b.size() == kLutFileSize);
  CHECK(std::string(b.begin(), b.begin() + 8) == "TANDMLUT");
  // The file holds the marker bins; the grow box's kGrow bins are not stored.
  ColorLut markers;
  for (int i = 0; i < ColorLut::kSize; ++i)
    markers.set(i, lut[i] == ColorLut::kMarker);
  CHECK(lut.grow_count() > 0);  // the grow box is on by default
  CHECK(decode_lut(b.data(), b.size(), "x.bin") == markers);
  auto fails = [](std::vector<uint8_t> v, const std::string& what) {
    try {
      decode_lut(v.data(), v.size(), "x.bin");
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).rfind("x.bin: " + what, 0) == 0;
    }
    return false;
  };
  auto m = b;
  m[0] = 'X';
  CHECK(fails(m, "not a lut.bin file"));
  m = b;
  m[8] = 2;
  CHECK(fails(m, "unsupported lut.bin version 2"));
  m = b;
  m[11] = 1;  // a LUT of raw camera RGB, from before the white balance
  CHECK(fails(m, "index space 1"));
  m = b;
  m.pop_back();
  CHECK(fails(m, "size 32799 bytes"));
  m = b;
  m[100] ^= 1;
  CHECK(fails(m, "CRC mismatch"));
  m = b;
  m[20] = 1;
  CHECK(fails(m, "reserved header bytes"));
  CHECK(fails({}, "not a lut.bin file"));
}

TEST_CASE("the YUYV table classifies like the RGB table", "[vision]") {
  const ColorLut rgb = ColorLut::from_model(ColorModel{});
  const ColorLut yuv = rgb.to_yuv();
  int agree = 0, n = 0;
  for (int r = 0; r < 256; r += 5) {
    for (int g = 0; g < 256; g += 5) {
      for (int b = 0; b < 256; b += 5) {
        const Yuv c = rgb_to_yuv({double(r), double(g), double(b)});
        const bool in_rgb = rgb.contains(r, g, b);
        const bool in_yuv =
            yuv[ColorLut::yuv_index(int(c.y + 0.5), int(c.u + 0.5), int(c.v + 0.5))] ==
            ColorLut::kMarker;
        agree += in_rgb == in_yuv;
        ++n;
      }
    }
  }
  CHECK(double(agree) / n > 0.985);  // the disagreements are bins on the box's surface
  // The ball's orange itself.
  const Yuv ball = rgb_to_yuv({121, 68, 9});
  CHECK(yuv[ColorLut::yuv_index(int(ball.y), int(ball.u), int(ball.v))]);
}

TEST_CASE("calibration: accepted where positives dominate, grown into negative-free bins",
          "[vision]") {
  ColorHistogram h;
  for (int i = 0; i < 50; ++i) {
    h.add(120, 70, 10, true);
    h.add(60, 35, 5, true);
    h.add(100, 100, 100, false);
  }
  h.add(100, 100, 100, true);  // a stray positive on a background colour
  for (int i = 0; i < 200; ++i)
    h.add(130, 36, 6, false);  // a red distractor right next to the ball's colour
  h.add(130, 36, 6, true);
  h.add(130, 36, 6, true);
  for (int i = 0; i < 2000; ++i)
    h.add(30, 60, 90, false);  // lots of background
  h.add(120, 70, 10, false);   // a few ball-coloured pixels in the background are fine
  CalibrationReport rep;
  const ColorLut lut = lut_from_histogram(h, CalibrationOptions{}, &rep);
  CHECK(lut.contains(120, 70, 10));
  CHECK(lut.contains(60, 35, 5));
  CHECK_FALSE(lut.contains(100, 100, 100));
  CHECK_FALSE(lut.contains(130, 36, 6));
  CHECK(rep.accepted_bins == 2);
  CHECK(rep.rejected_bins == 2);
  CHECK(rep.grown_bins > 0);
  CHECK(rep.positive_coverage == Approx(100.0 / 103.0));
  CHECK(rep.negative_leak == Approx(1.0 / 2251.0));
  // A neighbouring shade the samples missed is in through growing.
  CHECK(lut.contains(120, 76, 10));
}
