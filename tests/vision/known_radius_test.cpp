// The circle of known radius through the outer arc of a partly seen ball
// (known_radius_circle.hpp): synthetic contours of a lit cap, a cut disc, and shapes that
// are no ball of that radius.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "tandem/vision/known_radius_circle.hpp"

using tandem::vision::EdgePoint;
using tandem::vision::known_radius_centre;

namespace {

// A ball of radius r at the origin seen only where x <= cut (a lit cap whose terminator,
// or a guard's edge, is the line x = cut): its arc plus that line, with +-0.3 px jitter.
std::vector<EdgePoint> cut_disc(float r, float cut, std::mt19937* rng) {
  std::uniform_real_distribution<float> j(-0.3f, 0.3f);
  std::vector<EdgePoint> p;
  for (int k = 0; k < 48; ++k) {
    const float a = float(2.0 * M_PI * k / 48);
    const float x = r * std::cos(a), y = r * std::sin(a);
    if (x <= cut) p.push_back({x + j(*rng), y + j(*rng)});
  }
  const float h = std::sqrt(r * r - cut * cut);
  for (float y = -h; y <= h; y += 1.0f)
    p.push_back({cut + j(*rng), y + j(*rng)});
  return p;
}

}  // namespace

TEST_CASE("known radius: a lit cap or a cut ball is centred on the ball and not on the part seen",
          "[vision]") {
  std::mt19937 rng(7);
  for (const float r : {4.5f, 6.0f, 10.0f, 20.0f}) {
    for (const float cut_r : {0.0f, 0.3f, 0.5f}) {  // half the ball seen, or 65 %, or 75 %
      const auto p = cut_disc(r, cut_r * r, &rng);
      // Where the chords put it: the middle of the part seen.
      const float start = 0.5f * (cut_r * r - r);
      const auto f = known_radius_centre(p.data(), int(p.size()), r, start, 0.0f, 0.6f * r);
      INFO("r " << r << " cut at " << cut_r << " r");
      REQUIRE(f.found);
      CHECK(std::hypot(f.cx, f.cy) < std::max(0.6f, 0.05f * r));  // 1-2 px off from the start
      CHECK(f.outside <= int(p.size()) / 10);
    }
  }
}

TEST_CASE("known radius: a whole circle stays put and a strip is not found", "[vision]") {
  std::mt19937 rng(11);
  const auto whole = cut_disc(6.0f, 6.0f, &rng);  // nothing cut
  const auto f = known_radius_centre(whole.data(), int(whole.size()), 6.0f, 0.4f, -0.3f, 3.6f);
  REQUIRE(f.found);
  CHECK(std::hypot(f.cx, f.cy) < 0.3f);
  // A straight strip 30 px long, 6 px wide: no circle of radius 6 has 35 % of it on it.
  std::vector<EdgePoint> strip;
  for (float x = -15; x <= 15; x += 1.0f) {
    strip.push_back({x, -3.0f});
    strip.push_back({x, 3.0f});
  }
  const auto s = known_radius_centre(strip.data(), int(strip.size()), 6.0f, 0, 0, 3.6f);
  CHECK_FALSE(s.found);
  // Too few points to say anything.
  CHECK_FALSE(known_radius_centre(whole.data(), 4, 6.0f, 0, 0, 3.6f).found);
}
