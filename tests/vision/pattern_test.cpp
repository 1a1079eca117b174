// The pattern-level decisions of the detector (docs/vision.md §1.5-§1.7): the ball radius
// the triangle implies, the triple tests that reject noise-speck triples, and the centre
// of a lit cap (crescent) and of a ball cut by a rotor guard on synthetic frames.
#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "grid_frame.hpp"
#include "scoring.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenario_grid.hpp"
#include "tandem/vision/detector.hpp"
#include "tandem/vision/pattern_scale.hpp"

using namespace tandem;
using vision::DetectionStatus;
using vision::Detector;
using vision::DetectorConfig;
using vision_testing::model_lut;

namespace {

// A scenario-grid frame, and the detector's config with one decision turned off.
struct GridCase {
  int cell;
  uint64_t seed;
  void (*off)(DetectorConfig*);
};

struct GridFrame : vision_testing::Frame {
  DetectorConfig without;  // the case's decision off
};

void render_case(const GridCase& c, bool pattern, render::Renderer* r, GridFrame* f) {
  vision_testing::render_frame(vision_testing::grid_case(c.cell, c.seed, pattern), r, f);
  f->without = DetectorConfig{};
  c.off(&f->without);
}

// Each case's frame (with the pattern) is found with every decision on and missed with the
// case's one off: that decision is what finds it.
void check_each_decision(std::initializer_list<GridCase> cases) {
  render::Renderer r;
  GridFrame f;
  Detector all(640, 480, model_lut());
  for (const GridCase& c : cases) {
    render_case(c, true, &r, &f);
    Detector without(640, 480, model_lut(), f.without);
    INFO("cell " << c.cell << " seed " << c.seed);
    CHECK_FALSE(vision_scoring::score(without.detect(f.view), f.truth, 0.5).detected);
    CHECK(vision_scoring::score(all.detect(f.view), f.truth, 0.5).detected);
  }
}

// The pattern (outer balls 11 radii apart along y, the middle 5 radii along x) seen
// under weak perspective from yaw `yaw` and elevation `elev`, image roll `roll`, scale s.
void project(double yaw, double elev, double roll, double s, vision::ImagePoint out[3]) {
  const double pts[3][3] = {{0, -5.5, 0}, {0, 5.5, 0}, {5, 0, 0}};  // a, b, middle
  // Viewing direction d; image axes u (horizontal), v = d x u.
  const double d[3] = {-std::cos(elev) * std::cos(yaw), -std::cos(elev) * std::sin(yaw),
                       -std::sin(elev)};
  const double u[3] = {-std::sin(yaw), std::cos(yaw), 0};
  const double v[3] = {d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
                       d[0] * u[1] - d[1] * u[0]};
  for (int i = 0; i < 3; ++i) {
    const double x = pts[i][0] * u[0] + pts[i][1] * u[1] + pts[i][2] * u[2];
    const double y = pts[i][0] * v[0] + pts[i][1] * v[1] + pts[i][2] * v[2];
    out[i].x_px = float(300 + s * (std::cos(roll) * x - std::sin(roll) * y));
    out[i].y_px = float(200 + s * (std::sin(roll) * x + std::cos(roll) * y));
  }
}

// A 640x480 RGGB frame: a grey background at the reference grey world (gains 1) and one
// 4x4-supersampled orange disc at (cx, cy), radius r px, lit where lit(x, y) (dark
// elsewhere: the shaded side below the colour model) and hidden where hidden(x, y) (a
// dark rotor-guard rim in front of it).
template <class Lit, class Hidden>
std::vector<uint8_t> disc_frame(double cx, double cy, double r, Lit lit, Hidden hidden) {
  std::vector<uint8_t> f(640 * 480);
  const double bg[3] = {85, 110, 69}, ball[3] = {200, 125, 40}, shade[3] = {6, 4, 2},
               guard[3] = {20, 20, 20};
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const int ch = (y & 1) + (x & 1);  // RGGB: 0 R, 1 G, 2 B
      double sum = 0;
      for (int sy = 0; sy < 4; ++sy) {
        for (int sx = 0; sx < 4; ++sx) {
          const double px = x + (sx + 0.5) / 4 - 0.5, py = y + (sy + 0.5) / 4 - 0.5;
          const double* c = bg;
          if (hidden(px, py)) {
            c = guard;
          } else if (std::hypot(px - cx, py - cy) < r) {
            c = lit(px, py) ? ball : shade;
          }
          sum += c[ch];
        }
      }
      f[size_t(y) * 640 + size_t(x)] = uint8_t(std::lround(sum / 16));
    }
  }
  return f;
}

// Three orange discs (as disc_frame's) on its grey background, disc i lit where x >
// lit_from_x (its shaded side below the colour model).
struct Disc {
  double cx, cy, r, lit_from_x;
};
std::vector<uint8_t> discs_frame(const Disc (&discs)[3]) {
  std::vector<uint8_t> f(640 * 480);
  const double bg[3] = {85, 110, 69}, ball[3] = {200, 125, 40}, shade[3] = {6, 4, 2};
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const int ch = (y & 1) + (x & 1);  // RGGB: 0 R, 1 G, 2 B
      double sum = 0;
      for (int s = 0; s < 16; ++s) {
        const double px = x + (s % 4 + 0.5) / 4 - 0.5, py = y + (s / 4 + 0.5) / 4 - 0.5;
        const double* c = bg;
        for (const Disc& d : discs) {
          if (std::hypot(px - d.cx, py - d.cy) < d.r) c = px > d.lit_from_x ? ball : shade;
        }
        sum += c[ch];
      }
      f[size_t(y) * 640 + size_t(x)] = uint8_t(std::lround(sum / 16));
    }
  }
  return f;
}

double centre_error(const vision::Detection& d, double cx, double cy) {
  if (d.count < 1) return 1e9;
  return std::hypot(d.markers[0].x_px - cx, d.markers[0].y_px - cy);
}

}  // namespace

TEST_CASE("implied ball radius: the triangle's weak-perspective image gives the ball's size",
          "[vision]") {
  vision::ImagePoint p[3];
  for (double yaw : {0.0, 0.3, -0.6}) {
    for (double elev : {0.0, 0.4, 0.8}) {
      for (double roll : {0.0, 1.2}) {
        for (double s : {4.0, 15.0}) {
          project(yaw, elev, roll, s, p);
          INFO("yaw " << yaw << " elev " << elev << " roll " << roll << " s " << s);
          CHECK(vision::implied_ball_radius_px(p[0], p[1], p[2]) == Approx(s).epsilon(1e-4));
          // The outer pair's order does not matter.
          CHECK(vision::implied_ball_radius_px(p[1], p[0], p[2]) == Approx(s).epsilon(1e-4));
        }
      }
    }
  }
  CHECK(vision::implied_ball_radius_px(p[0], p[0], p[2]) == 0.0f);  // outer balls coincide
}

TEST_CASE("noise-speck triples: each pattern test rejects one the others let through", "[vision]") {
  // Pattern-free scenario-grid frames in which three small regions fitted the triangle's
  // layout (docs/vision.md §3.6): each claims the marker with one test off, none with all.
  // The one-member-stands-out test, added later, rejects the first and third too, and the
  // gap test (member_gap_test.cpp), later still, all but the fifth: they are off with theirs.
  const GridCase cases[] = {
      {4, 7304500000ull,
       [](DetectorConfig* c) {
         c->min_pair_gap = 0;  // discs overlap
         c->min_best_contrast_to_noise = 0;
         c->max_gap_fill = 0;
       }},
      {24, 13024500005ull,
       [](DetectorConfig* c) {
         c->max_scale_ratio = 0;
         c->max_gap_fill = 0;
         c->min_contrast = 16;  // the floor it was found at (at 12 even this loose one misses)
       }},
      {9, 13009500013ull,
       [](DetectorConfig* c) {
         c->min_contrast_to_noise = 0;
         c->min_best_contrast_to_noise = 0;
         c->max_gap_fill = 0;
       }},
      // specks along a dim red clutter rod, and on the rim of a pink clutter disc that the
      // grow box broke into pieces: no member stands well out of its surround
      {9, 15009500374ull,
       [](DetectorConfig* c) {
         c->min_best_contrast_to_noise = 0;
         c->max_gap_fill = 0;
       }},
      {18, 15018500429ull,
       [](DetectorConfig* c) {
         c->min_best_contrast_to_noise = 0;
         c->cap_max_outside = 0.10;  // the cap limit it was found at (at 0.40 a second
                                     // triple, with a cap, makes it ambiguous)
       }},
  };
  render::Renderer r;
  GridFrame f;
  Detector all(640, 480, model_lut());
  for (const GridCase& c : cases) {
    render_case(c, false, &r, &f);
    Detector loose(640, 480, model_lut(), f.without);
    const vision::ImageView v = f.view;
    INFO("cell " << c.cell << " seed " << c.seed);
    CHECK(loose.detect(v).status == DetectionStatus::Ok);
    CHECK(all.detect(v).status == DetectionStatus::TooFew);
  }
}

TEST_CASE("a lit cap (crescent): its centre is the ball's, from the contour's outer arc",
          "[vision]") {
  const double cx = 321.3, cy = 240.6, r = 5.8;  // a far ball: arc_max_radius_px
  // Light from +x: the half of the ball beyond 0.5 r on the other side is in shade.
  const auto frame = disc_frame(
      cx, cy, r, [&](double x, double) { return x > cx - 0.5 * r; },
      [](double, double) { return false; });
  const vision::ImageView v{frame.data(), 640, 480, 640, vision::PixelFormat::BayerRggb};
  DetectorConfig chords;  // the partial-ball circle off, so only the chords measure it
  chords.partial_rht.min_inlier_fraction = 0;
  chords.outer_arc_centre = false;
  DetectorConfig arc = chords;
  arc.outer_arc_centre = true;
  Detector a(640, 480, model_lut(), chords), b(640, 480, model_lut(), arc);
  Detector dflt(640, 480, model_lut());
  const double e_chords = centre_error(a.detect(v), cx, cy);
  const double e_arc = centre_error(b.detect(v), cx, cy);
  const double e_default = centre_error(dflt.detect(v), cx, cy);
  INFO("chords " << e_chords << " px, outer arc " << e_arc << " px, default " << e_default);
  CHECK(e_chords > 1.0);  // the cap's chord midpoints move a quarter radius towards the light
  CHECK(e_arc < 0.75);
  CHECK(e_default < 0.75);
}

TEST_CASE("a ball cut by a rotor guard: centred on its circle, not on the part seen", "[vision]") {
  const double cx = 300.4, cy = 250.7, r = 5.8;
  // A guard rim 3 px wide across the ball, 0.55 r from its centre.
  const auto frame = disc_frame(
      cx, cy, r, [](double, double) { return true; },
      [&](double x, double) { return x > cx + 0.55 * r && x < cx + 0.55 * r + 3; });
  const vision::ImageView v{frame.data(), 640, 480, 640, vision::PixelFormat::BayerRggb};
  Detector det(640, 480, model_lut());
  const vision::Detection& d = det.detect(v);
  REQUIRE(d.count == 1);
  CHECK(d.counters.round_regions == 1u);  // round (a partial ball), not merely ragged
  INFO("centre error " << centre_error(d, cx, cy) << " px");
  CHECK(centre_error(d, cx, cy) < 0.2 * r);  // the scoring's tolerance is 0.35 r
}

TEST_CASE("balls seen only in part: each decision finds a triple the detector missed without it",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §3.6) in which one ball is a lit cap or cut
  // by the rotor guard: found with every decision on, missed with the one named off.
  check_each_decision({
      // a cut ball's chords centre 3 px into the part seen: recentred on its partners' radius
      {11, 7311000001ull, [](DetectorConfig* c) { c->member_refit_ratio = 0; }},
      // a lit cap that fails every circle test: a cap, confirmed by its partners' circle
      {15, 7315000004ull, [](DetectorConfig* c) { c->cap_min_fraction = 0; }},
      // a guarded ball whose edge points fail the aspect test: partial after all
      {18, 7318000019ull, [](DetectorConfig* c) { c->elongated_partial = false; }},
      // light from straight above: three far balls' lit caps, each centre 2-3 px towards the
      // light, moved back off it onto the circle the triangle implies
      {12, 9312000001ull, [](DetectorConfig* c) { c->shade_max_radius_px = 0; }},
  });
}

TEST_CASE("a far dim ball seeded between the probes: its grow-box probe's block seeds it",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §1.3, §3.6) in which one whole 4.3-4.5 px
  // ball's seed-coloured cells all lie between the probes, which see only its grow-box
  // colour: found with the block seed, missed without it.
  auto no_block_seed = [](DetectorConfig* c) { c->seed_in_grow_block = false; };
  check_each_decision({{32, 7332000003ull, no_block_seed},
                       {26, 9326000024ull, no_block_seed},
                       {1, 16001000023ull, no_block_seed}});
}

TEST_CASE("a far ball whose bbox a ragged rim grew: the small-region fill bound keeps it",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §1.4, §3.6) in which one whole 4.1-5.2 px
  // ball's region fills 0.45-0.47 of its bbox (under 16 px): found with min_fill_small,
  // missed with min_fill (0.5) for it too.
  auto one_fill_bound = [](DetectorConfig* c) { c->min_fill_small = c->min_fill; };
  check_each_decision({{9, 16009000000ull, one_fill_bound},
                       {23, 16023000087ull, one_fill_bound},
                       {9, 9309000040ull, one_fill_bound}});
}

TEST_CASE("a clutter sphere beside two balls: the members' colour test keeps the true triple",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §1.7, §3.6) in which a red or brown clutter
  // sphere of the balls' size forms a consistent triple with two of them and, its radius
  // nearer theirs, was chosen over the third ball: found with the colour test, missed
  // without it.
  auto no_colour_test = [](DetectorConfig* c) { c->max_colour_difference = 0; };
  check_each_decision({{10, 25010000994ull, no_colour_test},
                       {14, 19014000059ull, no_colour_test},
                       {12, 16012000025ull, no_colour_test}});
}

TEST_CASE("half a small ball: its 2 : 1 bbox goes on to the partial circle and cap tests",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §1.4, §3.6) in which a 4-5 px ball's lit
  // cap, or its part beside a rotor guard, has a bbox of 6 x 12 px or so, beyond max_aspect
  // (+ 2 px): found with the half-disc allowance, missed without it.
  auto no_half_disc = [](DetectorConfig* c) { c->half_disc_max_px = 0; };
  check_each_decision({{15, 25015000176ull, no_half_disc},    // exposure -1 EV
                       {13, 25013000807ull, no_half_disc},    // fill light off
                       {24, 25024000684ull, no_half_disc}});  // gain 4x
}

TEST_CASE("a cap whose blurred rim runs past its partners' circle is still confirmed", "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §1.7, §3.6) in which a ball's lit cap has
  // 20-25 % of its edge points outside the circle its partners imply: found with
  // cap_max_outside 0.40, missed with a cut ball's 0.10 (the limit before).
  auto cut_balls_limit = [](DetectorConfig* c) { c->cap_max_outside = 0.10; };
  check_each_decision({{15, 25015000280ull, cut_balls_limit},    // exposure -1 EV
                       {24, 25024000767ull, cut_balls_limit},    // gain 4x
                       {31, 25031000071ull, cut_balls_limit}});  // blur 6 px
}

TEST_CASE("a crescent with under 55 % of its edge points on its partners' circle is confirmed",
          "[vision]") {
  // Scenario-grid frames (docs/vision.md §1.7, §3.6) in which a 7-15 px ball is a lit cap
  // with 41-54 % of its edge points on the circle its partners imply: found with
  // cap_min_fraction 0.40, missed with 0.55 (the limit before).
  auto half_limit = [](DetectorConfig* c) { c->cap_min_fraction = 0.55; };
  check_each_decision({{15, 31015001387ull, half_limit},    // exposure -1 EV
                       {24, 31024001376ull, half_limit},    // gain 4x
                       {31, 31031001926ull, half_limit}});  // blur 6 px
}

TEST_CASE("a near ball whose shaded half gives no edge step is still measured", "[vision]") {
  // Scenario-grid frames (docs/vision.md §1.5, §3.6) in which a 14-39 px ball has edge
  // points on 0.8-1.0 of its bbox's rows and columns, its shaded half lost in the dark
  // background: found with large_edges_fraction 0.8, missed with 1.0 (the count before).
  auto one_per_line = [](DetectorConfig* c) { c->large_edges_fraction = 1.0; };
  check_each_decision({{18, 31018000089ull, one_per_line},    // 3000 K
                       {18, 31018001726ull, one_per_line},    // 3000 K
                       {15, 31015001966ull, one_per_line}});  // exposure -1 EV
}

TEST_CASE("far balls at a dim exposure: the contrast floor leaves their noise to the CNR test",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §1.4, §3.6) in which 4.2-5.3 px balls stand
  // 12-16 out of their background ring, at 3-10 times its noise: found with min_contrast
  // 12, missed with 16 (the floor before).
  auto floor_16 = [](DetectorConfig* c) { c->min_contrast = 16; };
  check_each_decision({{15, 25015000090ull, floor_16},    // exposure -1 EV
                       {13, 25013000492ull, floor_16},    // fill light off
                       {20, 25020000374ull, floor_16}});  // 5000 K
}

TEST_CASE("a far ball cut by a rotor guard: the light is read from its partners, not its cut",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §3.6) in which the guard cuts a 7-8 px ball
  // from below, lit from above: the cut is its highest step, and the light read from all
  // three members pointed at the cut, so the shade shift moved the ball 1-1.5 px the
  // wrong way (missed before; found with the light read from each member's partners).
  const GridCase cases[] = {
      {33, 16033000013ull, [](DetectorConfig*) {}},  // occlusion one ball
      {4, 9304000029ull, [](DetectorConfig*) {}},    // azimuth 180 deg
      {26, 7326000026ull, [](DetectorConfig*) {}},   // Bayer GRBG
  };
  render::Renderer r;
  GridFrame f;
  Detector d(640, 480, model_lut());
  for (const GridCase& c : cases) {
    render_case(c, true, &r, &f);
    INFO("cell " << c.cell << " seed " << c.seed);
    CHECK(vision_scoring::score(d.detect(f.view), f.truth, 0.5).detected);
  }
}

TEST_CASE("three ragged balls: their triple is tried, though no member is clean", "[vision]") {
  // A scenario-grid tuning frame (docs/vision.md §3.6, light at 10 deg elevation) whose
  // three balls all pass only the loose circle test: found, every marker ragged.
  const GridCase c{8, 9308000034ull, [](DetectorConfig*) {}};
  render::Renderer r;
  GridFrame f;
  render_case(c, true, &r, &f);
  Detector d(640, 480, model_lut());
  const vision::Detection& got = d.detect(f.view);
  CHECK(vision_scoring::score(got, f.truth, 0.5).detected);
  REQUIRE(got.count == 3);
  for (int i = 0; i < 3; ++i) {
    const vision::Marker& m = got.markers[size_t(i)];
    INFO("marker " << i << " inliers " << m.roundness << " votes " << m.votes);
    const DetectorConfig dflt;
    CHECK((m.roundness < dflt.whole_inlier_fraction || m.votes < dflt.whole_vote_fraction));
  }
}

TEST_CASE("a ball cut along a line with no step there: the partial circle centres it", "[vision]") {
  // A scenario-grid tuning frame (docs/vision.md §3.6, 5000 K) in which the rotor guard
  // cuts a near ball against its shaded side: no row has both edges, so the chords give
  // no centre; the circle through the rest of its contour does.
  const GridCase c{20, 9320000006ull, [](DetectorConfig*) {}};
  render::Renderer r;
  GridFrame f;
  render_case(c, true, &r, &f);
  Detector d(640, 480, model_lut());
  CHECK(vision_scoring::score(d.detect(f.view), f.truth, 0.5).detected);
}

TEST_CASE("a near ball cut along a line: its partners' circle is sought within a radius",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §3.6) in which the rotor guard cuts a
  // 17-30 px ball against its shaded side: its provisional centre, the mean of its edge
  // points (all on the arc), lies 9-20 px (0.6-0.7 r) from the ball's, beyond the 0.6 r
  // that the circle of its partners' radius was sought within; missed before, found now.
  const GridCase cases[] = {
      {20, 25020000046ull, [](DetectorConfig*) {}},  // light 5000 K, middle ball 25 px
      {4, 25004000365ull, [](DetectorConfig*) {}},   // azimuth 180 deg, outer ball 18 px
      {31, 25031000429ull, [](DetectorConfig*) {}},  // blur 6 px, middle ball 30 px
  };
  render::Renderer r;
  GridFrame f;
  Detector d(640, 480, model_lut());
  for (const GridCase& c : cases) {
    render_case(c, true, &r, &f);
    INFO("cell " << c.cell << " seed " << c.seed);
    CHECK(vision_scoring::score(d.detect(f.view), f.truth, 0.5).detected);
  }
}

TEST_CASE("a near pattern's radii are compared at one depth: the middle ball is nearer",
          "[vision]") {
  // Scenario-grid tuning frames (docs/vision.md §3.6), the outer balls 0.43 m away: the
  // middle ball is 38 px, 1.36x the outer ones, and the guard cuts an outer one, whose radius
  // (half its longest chords, one of them cut) is 24 px: 1.6x under the middle one, which
  // failed max_radius_ratio; missed before, found with the middle one taken back to their depth.
  const GridCase cases[] = {
      {17, 25017000019ull, [](DetectorConfig*) {}},  // exposure +1 EV
      {25, 25025000438ull, [](DetectorConfig*) {}},  // Bayer RGGB
      {30, 25030000837ull, [](DetectorConfig*) {}},  // blur 3 px
  };
  render::Renderer r;
  GridFrame f;
  Detector d(640, 480, model_lut());
  for (const GridCase& c : cases) {
    render_case(c, true, &r, &f);
    INFO("cell " << c.cell << " seed " << c.seed);
    CHECK(vision_scoring::score(d.detect(f.view), f.truth, 0.5).detected);
  }
}

TEST_CASE("the middle ball's expected radius comes from the camera's focal length", "[vision]") {
  // A wide-angle camera (f = 240 px): outer balls of 8 px are 30 radii away, so the middle
  // ball, 5 radii nearer, is 9.6 px (the reference camera's 600 px would make it 8.57 px).
  // It is a lit cap, recentred on the circle of the radius its partners imply.
  const double f_px = 240, r = 8, r_mid = r / (1 - r / (f_px / 5));
  const double mx = 315.3, my = 244.6;
  const Disc discs[3] = {
      {300.4, 200.2, r, 0}, {300.4, 288.2, r, 0}, {mx, my, r_mid, mx - 0.3 * r_mid}};
  const auto frame = discs_frame(discs);
  const vision::ImageView v{frame.data(), 640, 480, 640, vision::PixelFormat::BayerRggb};
  DetectorConfig wide;
  wide.focal_length_px = f_px;
  Detector camera(640, 480, model_lut(), wide), reference(640, 480, model_lut());
  const vision::Detection d = camera.detect(v);
  const vision::Detection d600 = reference.detect(v);
  REQUIRE(d.count == 3);
  REQUIRE(d600.count == 3);
  const double e = std::hypot(d.markers[1].x_px - mx, d.markers[1].y_px - my);
  const double e600 = std::hypot(d600.markers[1].x_px - mx, d600.markers[1].y_px - my);
  INFO("middle ball's centre error: f = 240 px " << e << " px, 600 px " << e600 << " px");
  CHECK(e < 0.5);
  CHECK(e600 > 0.8);
}
