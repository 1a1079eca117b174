// The RHT circle test on synthetic contours: discs against squares, triangles and
// ellipses, with and without the second-moment normalisation the detector applies.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "tandem/vision/rht.hpp"

using namespace tandem::vision;

namespace {

enum class Shape { Disc, Square, Triangle, Ellipse };

// Boundary pixels of a rasterised shape of diameter `d` px (random sub-pixel centre and
// rotation), each moved by uniform noise of +-`jitter` px: a lattice contour like the
// detector's edge points.
std::vector<EdgePoint> contour(Shape s, double d, double aspect, std::mt19937* rng, double jitter) {
  std::uniform_real_distribution<double> u(0, 1);
  const double cx = u(*rng), cy = u(*rng), rot = u(*rng) * M_PI;
  const double r = d / 2;
  auto inside = [&](double x, double y) {
    const double dx = x - cx, dy = y - cy;
    const double a = std::cos(rot) * dx + std::sin(rot) * dy,
                 b = -std::sin(rot) * dx + std::cos(rot) * dy;
    switch (s) {
      case Shape::Disc:
        return a * a + b * b <= r * r;
      case Shape::Square:
        return std::fabs(a) <= r * 0.886 && std::fabs(b) <= r * 0.886;  // same area
      case Shape::Triangle: {
        // Equilateral, same area as the disc: circumradius 1.555 r, inradius half that;
        // inside where the point is within the inradius along all three edge normals.
        const double in = 0.5 * 1.555 * r;
        for (double ang : {-M_PI / 2, M_PI / 6, 5 * M_PI / 6}) {
          if (a * std::cos(ang) + b * std::sin(ang) > in) return false;
        }
        return true;
      }
      case Shape::Ellipse: {
        const double ra = r * std::sqrt(aspect), rb = r / std::sqrt(aspect);
        return a * a / (ra * ra) + b * b / (rb * rb) <= 1;
      }
    }
    return false;
  };
  std::vector<EdgePoint> pts;
  const int lim = int(d) + 3;
  for (int y = -lim; y <= lim; ++y) {
    for (int x = -lim; x <= lim; ++x) {
      if (!inside(x, y)) continue;
      if (inside(x - 1, y) && inside(x + 1, y) && inside(x, y - 1) && inside(x, y + 1)) continue;
      pts.push_back({float(x + jitter * (2 * u(*rng) - 1)), float(y + jitter * (2 * u(*rng) - 1))});
    }
  }
  return pts;
}

double accepted(Shape s, double d, double aspect, bool normalise, int trials = 400) {
  std::mt19937 rng(uint32_t(d * 1000 + int(s) * 7 + aspect * 13));
  int ok = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<EdgePoint> p = contour(s, d, aspect, &rng, 0.3);
    if (p.size() < 3) continue;
    float mx = 0, my = 0;
    for (const auto& q : p) {
      mx += q.x / float(p.size());
      my += q.y / float(p.size());
    }
    if (normalise) normalize_moments(p.data(), int(p.size()), &mx, &my);
    const RhtResult r =
        rht_circle_test(p.data(), int(p.size()), mx, my, float(d / 2), uint32_t(t), RhtConfig{});
    ok += r.round ? 1 : 0;
  }
  return double(ok) / trials;
}

}  // namespace

TEST_CASE("RHT on plain contours: discs pass, squares, triangles and ellipses fail", "[vision]") {
  std::printf(
      "RHT acceptance (400 trials, 0.3 px jitter), plain contours:\n"
      "  diameter  disc  square  triangle  ellipse1.5\n");
  for (double d : {8.0, 12.0, 16.0, 24.0, 40.0}) {
    const double disc = accepted(Shape::Disc, d, 1, false),
                 sq = accepted(Shape::Square, d, 1, false),
                 tri = accepted(Shape::Triangle, d, 1, false),
                 el = accepted(Shape::Ellipse, d, 1.5, false);
    std::printf("  %6.0f px  %4.0f%%  %5.0f%%  %7.0f%%  %9.0f%%\n", d, 100 * disc, 100 * sq,
                100 * tri, 100 * el);
    CHECK(disc >= 0.97);
    if (d >= 16) {
      CHECK(sq <= 0.10);
      CHECK(tri <= 0.05);
      CHECK(el <= 0.05);
    }
  }
}

TEST_CASE("RHT after moment normalisation: ellipses pass (motion blur), corners still fail",
          "[vision]") {
  std::printf(
      "RHT acceptance after moment normalisation:\n"
      "  diameter  disc  square  triangle  ellipse1.5\n");
  for (double d : {8.0, 12.0, 16.0, 24.0, 40.0}) {
    const double disc = accepted(Shape::Disc, d, 1, true), sq = accepted(Shape::Square, d, 1, true),
                 tri = accepted(Shape::Triangle, d, 1, true),
                 el = accepted(Shape::Ellipse, d, 1.5, true);
    std::printf("  %6.0f px  %4.0f%%  %5.0f%%  %7.0f%%  %9.0f%%\n", d, 100 * disc, 100 * sq,
                100 * tri, 100 * el);
    CHECK(disc >= 0.97);
    CHECK(el >= 0.9);
    if (d >= 16) {
      CHECK(sq <= 0.10);
      CHECK(tri <= 0.05);
    }
  }
}

TEST_CASE("normalize_moments: an ellipse becomes a circle of the same area", "[vision]") {
  std::vector<EdgePoint> p;
  for (int i = 0; i < 360; ++i) {
    const double t = i * M_PI / 180, a = 12, b = 6, rot = 0.5;
    const double x = a * std::cos(t), y = b * std::sin(t);
    p.push_back({float(100 + std::cos(rot) * x - std::sin(rot) * y),
                 float(50 + std::sin(rot) * x + std::cos(rot) * y)});
  }
  float mx, my;
  const float ratio = normalize_moments(p.data(), int(p.size()), &mx, &my);
  CHECK(ratio == Approx(2.0).epsilon(1e-3));
  CHECK(mx == Approx(100).margin(1e-3));
  for (const auto& q : p)
    CHECK(std::hypot(q.x - mx, q.y - my) == Approx(std::sqrt(12.0 * 6.0)).epsilon(1e-3));
}

TEST_CASE("RHT is deterministic per seed and needs three points", "[vision]") {
  std::mt19937 rng(1);
  const auto p = contour(Shape::Disc, 20, 1, &rng, 0.3);
  const RhtResult a = rht_circle_test(p.data(), int(p.size()), 0.5f, 0.5f, 10, 42, RhtConfig{});
  const RhtResult b = rht_circle_test(p.data(), int(p.size()), 0.5f, 0.5f, 10, 42, RhtConfig{});
  CHECK(a.cx == b.cx);
  CHECK(a.vote_fraction == b.vote_fraction);
  CHECK(a.inlier_fraction == b.inlier_fraction);
  CHECK(a.r == Approx(10).margin(0.6));
  CHECK_FALSE(rht_circle_test(p.data(), 2, 0, 0, 10, 1, RhtConfig{}).round);
}
