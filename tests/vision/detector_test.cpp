// The detector on rendered frames: every Bayer phase and YUYV, shapes that are and are
// not balls, tracking against the full scan, invalid frames, counters.
#include <catch2/catch.hpp>
#include <cmath>

#include "grid_frame.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"
#include "tandem/vision/detector.hpp"

using namespace tandem;
using vision::DetectionStatus;
using vision::Detector;
using vision::PixelFormat;
using vision_testing::model_lut;

namespace {

vision::ImageView view(const std::vector<uint8_t>& f, PixelFormat fmt) {
  return {f.data(), 640, 480, 640 * vision::bytes_per_pixel(fmt), fmt};
}

// Distance from a marker to the nearest true ball centre (exposure-averaged silhouette).
double miss_px(const vision::Marker& m, const render::GroundTruth& t) {
  double best = 1e9;
  for (const auto& b : t.balls)
    best = std::min(
        best, std::hypot(m.x_px - b.exposure_centroid_px.x(), m.y_px - b.exposure_centroid_px.y()));
  return best;
}

bool same_markers(const vision::Detection& a, const vision::Detection& b) {
  if (a.count != b.count) return false;
  for (int i = 0; i < a.count; ++i) {
    const auto &p = a.markers[size_t(i)], &q = b.markers[size_t(i)];
    if (p.x_px != q.x_px || p.y_px != q.y_px || p.radius_px != q.radius_px ||
        p.roundness != q.roundness || p.votes != q.votes || p.area_px != q.area_px ||
        p.bbox_x_px != q.bbox_x_px || p.bbox_y_px != q.bbox_y_px) {
      return false;
    }
  }
  return true;
}

// The same count, and every centre and radius within tol_px.
bool close_markers(const vision::Detection& a, const vision::Detection& b, double tol_px) {
  if (a.count != b.count) return false;
  for (int i = 0; i < a.count; ++i) {
    const auto &p = a.markers[size_t(i)], &q = b.markers[size_t(i)];
    if (std::hypot(p.x_px - q.x_px, p.y_px - q.y_px) > tol_px ||
        std::fabs(p.radius_px - q.radius_px) > tol_px) {
      return false;
    }
  }
  return true;
}

bool same(const vision::Detection& a, const vision::Detection& b) {
  return a.status == b.status && same_markers(a, b);
}

}  // namespace

TEST_CASE("all four Bayer phases and YUYV: the same three balls", "[vision]") {
  Detector det(640, 480, model_lut());
  render::Renderer r;
  for (double d : {0.8, 1.6, 2.6}) {
    render::HoverOptions o;
    o.distance_m = d;
    double ref_y[3] = {0, 0, 0};
    for (auto fmt : {PixelFormat::BayerRggb, PixelFormat::BayerGrbg, PixelFormat::BayerGbrg,
                     PixelFormat::BayerBggr, PixelFormat::Yuyv}) {
      o.format = fmt;
      render::GroundTruth t;
      const auto frame = r.render(render::hover_scene(11, o), &t);
      const auto& det_result = det.detect(view(frame, fmt));
      INFO(vision::to_string(fmt) << " at " << d << " m");
      REQUIRE(det_result.status == DetectionStatus::Ok);
      for (int i = 0; i < 3; ++i) {
        const auto& m = det_result.markers[size_t(i)];
        CHECK(miss_px(m, t) < 1.0);
        CHECK(m.radius_px == Approx(t.balls[1].radius_px).epsilon(0.25));
        if (fmt == PixelFormat::BayerRggb) ref_y[i] = m.y_px;
        CHECK(m.y_px == Approx(ref_y[i]).margin(0.8));  // phases agree within noise
      }
      CHECK(det_result.markers[0].y_px < det_result.markers[1].y_px);  // sorted by image y
      CHECK(det_result.full_scan);
      CHECK_FALSE(det_result.tracked);
    }
  }
}

// A blurred orange disc (Gaussian PSF sigma_px) at (cx, cy) on a grey-green background,
// sampled in Bayer phase `fmt` (each pixel its own channel at its own position).
std::vector<uint8_t> blurred_disc(PixelFormat fmt, double cx, double cy, double r,
                                  double sigma_px) {
  const double bg[3] = {85, 110, 69}, ball[3] = {200, 125, 40};
  std::vector<double> cover(640 * 480, 0.0), tmp(640 * 480, 0.0);
  const int x0 = int(cx - r) - 2, x1 = int(cx + r) + 2, y0 = int(cy - r) - 2, y1 = int(cy + r) + 2;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int s = 0; s < 64; ++s)  // 8 x 8 samples; pixel centres at integers
        cover[size_t(y * 640 + x)] +=
            std::hypot(x + (s % 8 + 0.5) / 8 - 0.5 - cx, y + (s / 8 + 0.5) / 8 - 0.5 - cy) < r
                ? 1.0 / 64
                : 0.0;
  const int k = int(std::ceil(3 * sigma_px));
  auto blur = [&](const std::vector<double>& in, std::vector<double>& out, int step) {
    for (int y = y0 - k; y <= y1 + k; ++y) {
      for (int x = x0 - k; x <= x1 + k; ++x) {
        double acc = 0, wsum = 0;
        for (int i = -k; i <= k; ++i) {
          const double w = std::exp(-0.5 * i * i / (sigma_px * sigma_px));
          acc += w * in[size_t(y * 640 + x + i * step)];
          wsum += w;
        }
        out[size_t(y * 640 + x)] = acc / wsum;
      }
    }
  };
  blur(cover, tmp, 1);
  blur(tmp, cover, 640);
  std::vector<uint8_t> f(640 * 480);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const int ch = vision::bayer_channel(fmt, x, y);
      const double c = cover[size_t(y * 640 + x)];
      f[size_t(y * 640 + x)] = uint8_t(std::lround(bg[ch] * (1 - c) + ball[ch] * c));
    }
  }
  return f;
}

// An orange ball is seen mostly in R, which sits at another corner of the quad in each
// Bayer phase: taken at the quad's centre, the phases' centres differ by ~0.35 px in x and
// y (R in an odd column or row against an even one). Measured where R and B sample it, a
// phase moves the mean centre of blurred discs by less than 0.1 px.
TEST_CASE("Bayer phases: a ball is measured where R and B sample it", "[vision]") {
  Detector det(640, 480, model_lut());
  const PixelFormat phases[4] = {PixelFormat::BayerRggb, PixelFormat::BayerGrbg,
                                 PixelFormat::BayerGbrg, PixelFormat::BayerBggr};
  for (int p = 0; p < 4; ++p) {
    double sx = 0, sy = 0;
    int n = 0;
    for (int i = 0; i < 16; ++i) {
      const double cx = 300 + 0.53 * i, cy = 240 + 0.37 * ((5 * i) % 16), r = 4 + 0.5 * i;
      const auto f = blurred_disc(phases[p], cx, cy, r, 1.5);
      const vision::Detection& d = det.detect(view(f, phases[p]));
      if (d.count != 1) continue;
      sx += d.markers[0].x_px - cx;
      sy += d.markers[0].y_px - cy;
      ++n;
    }
    INFO(vision::to_string(phases[p])
         << ": mean offset " << sx / n << ", " << sy / n << " px over " << n << " discs");
    REQUIRE(n == 16);
    CHECK(std::fabs(sx / n) < 0.1);
    CHECK(std::fabs(sy / n) < 0.1);
  }
}

TEST_CASE("shapes: orange discs pass, squares and triangles do not, ellipses by aspect",
          "[vision]") {
  // Flat orange cards 2 m in front of the camera, no pattern, no other clutter.
  Detector det(640, 480, model_lut());
  render::Renderer r;
  struct Case {
    render::ClutterShape shape;
    double size_m, aspect;
    bool round;
  };
  // At 2 m, 0.02 m is 12 px across: 0.03-0.08 m radius is 18-48 px.
  const Case cases[] = {
      {render::ClutterShape::Disc, 0.03, 1.0, true},
      {render::ClutterShape::Disc, 0.06, 1.0, true},
      {render::ClutterShape::Disc, 0.06, 1.3, true},
      {render::ClutterShape::Disc, 0.06, 2.0, false},
      {render::ClutterShape::Rectangle, 0.03, 1.0, false},
      {render::ClutterShape::Rectangle, 0.06, 1.0, false},
      {render::ClutterShape::Triangle, 0.05, 1.0, false},
      {render::ClutterShape::Triangle, 0.08, 1.0, false},
  };
  for (const Case& c : cases) {
    for (int k = 0; k < 4; ++k) {  // four in-plane angles
      render::Scene s;
      s.show_pattern = false;
      s.show_hull = false;
      s.clutter.count = 0;
      s.sensor.psf_sigma_px = 1.0;
      const Eigen::Matrix3d rc = (Eigen::Matrix3d() << 0, 0, 1, 1, 0, 0, 0, 1, 0).finished();
      s.world_from_camera.linear() = rc;  // looking north, level
      s.world_from_camera.translation() = Eigen::Vector3d(0, 0, -1.2);
      render::ClutterObject o;
      o.shape = c.shape;
      o.centre_world = Eigen::Vector3d(2.0, 0.1 * k - 0.15, -1.2 + 0.05 * k);
      // A tilted disc is an ellipse of aspect 1 / cos(tilt).
      const double tilt = std::acos(1.0 / c.aspect);
      o.normal_world = Eigen::Vector3d(-std::cos(tilt), std::sin(tilt), 0);
      o.u_world = Eigen::AngleAxisd(0.4 * k, o.normal_world) * Eigen::Vector3d(0, 0, 1);
      o.size_u_m = c.size_m;
      o.size_v_m = c.shape == render::ClutterShape::Triangle ? c.size_m * 0.9 : c.size_m;
      o.albedo = s.ball_albedo;
      s.extra_clutter = {o};
      const auto frame = r.render(s, nullptr);
      const auto& d = det.detect(view(frame, PixelFormat::BayerRggb));
      INFO("shape " << int(c.shape) << " size " << c.size_m << " aspect " << c.aspect << " angle "
                    << k);
      CHECK(d.counters.round_regions == (c.round ? 1u : 0u));
      if (c.round) CHECK(d.markers[0].roundness > 0.8);
    }
  }
}

TEST_CASE("tracking mode gives the full scan's result, and falls back to it", "[vision]") {
  Detector full(640, 480, model_lut());
  Detector trk(640, 480, model_lut());
  render::Renderer r;
  render::HoverOptions o;
  const render::HoverSequence seq(21, o);
  vision::Detection prev;
  int tracked = 0, equal_sets = 0, same_gains = 0;
  for (int k = 0; k < 90; ++k) {
    const auto frame = r.render(seq.frame(k), nullptr);
    const vision::Detection a = full.detect(view(frame, PixelFormat::BayerRggb));
    const vision::Detection& b = trk.track(view(frame, PixelFormat::BayerRggb), prev);
    INFO("frame " << k << ", gains R/B: full scan " << a.gain_r << " / " << a.gain_b
                  << ", tracking " << b.gain_r << " / " << b.gain_b);
    REQUIRE(a.status == DetectionStatus::Ok);
    if (k == 0) CHECK(b.full_scan);  // nothing to track yet
    // Tracking keeps the last full scan's white balance; the full scan's own estimate
    // moves by a step of 1/128 now and then as the scene moves under the same light.
    const bool gains = a.gain_r == b.gain_r && a.gain_b == b.gain_b;
    same_gains += gains;
    CHECK(std::fabs(a.gain_r - b.gain_r) <= 2.0f / 128);
    CHECK(std::fabs(a.gain_b - b.gain_b) <= 2.0f / 128);
    if (b.tracked) {
      ++tracked;
      // The windows probe a subset of the full scan's grid and grow the very same regions:
      // with the same gains the markers are the same to the last bit. Only round regions
      // elsewhere, which the windows do not see, can make the full scan's status ambiguous.
      CHECK(b.counters.probes < a.counters.probes / 5);
      if (!gains) {
        CHECK(close_markers(a, b, 0.1));
      } else if (!same_markers(a, b)) {
        FAIL_CHECK("tracked markers differ from the full scan's with the same gains");
      } else if (b.counters.round_regions == a.counters.round_regions) {
        ++equal_sets;
        CHECK(same(a, b));
      } else {
        CHECK(b.counters.round_regions < a.counters.round_regions);
      }
    } else {
      CHECK(same(a, b));  // fell back to the full scan
    }
    prev = b;
  }
  CHECK(same_gains >= 60);
  CHECK(tracked >= 85);
  CHECK(equal_sets >= 5);  // frames where the clutter had no round region of its own
  // Markers from somewhere else entirely: the windows find nothing, the full scan runs.
  const auto frame = r.render(seq.frame(5), nullptr);
  vision::Detection far = full.detect(view(frame, PixelFormat::BayerRggb));
  for (auto& m : far.markers)
    m.x_px = 40;
  const vision::Detection fresh = full.detect(view(frame, PixelFormat::BayerRggb));
  const vision::Detection& fb = trk.track(view(frame, PixelFormat::BayerRggb), far);
  CHECK_FALSE(fb.tracked);
  CHECK(fb.full_scan);
  CHECK(same(fresh, fb));
}

TEST_CASE("invalid frames and a frame with nothing in it", "[vision]") {
  Detector det(640, 480, model_lut());
  std::vector<uint8_t> grey(640 * 480, 90);
  CHECK(det.detect({nullptr, 640, 480, 640, PixelFormat::BayerRggb}).status ==
        DetectionStatus::InvalidFrame);
  CHECK(det.detect({grey.data(), 320, 240, 320, PixelFormat::BayerRggb}).status ==
        DetectionStatus::InvalidFrame);
  CHECK(det.detect({grey.data(), 640, 480, 639, PixelFormat::BayerRggb}).status ==
        DetectionStatus::InvalidFrame);
  CHECK(det.detect({grey.data(), 640, 480, 640, PixelFormat::Yuyv}).status ==
        DetectionStatus::InvalidFrame);
  const auto& d = det.detect({grey.data(), 640, 480, 640, PixelFormat::BayerRggb});
  CHECK(d.status == DetectionStatus::TooFew);
  CHECK(d.count == 0);
  CHECK(d.counters.probes == 160u * 120u);  // the 4x4 grid
  CHECK(d.counters.cells_classified == d.counters.probes);
  CHECK(d.counters.regions == 0u);
  CHECK_THROWS_AS(Detector(641, 480, model_lut()), std::invalid_argument);
  vision::DetectorConfig bad;
  bad.grid_step_px = 3;
  CHECK_THROWS_AS(Detector(640, 480, model_lut(), bad), std::invalid_argument);
}

TEST_CASE("counters account for every region", "[vision]") {
  Detector det(640, 480, model_lut());
  render::Renderer r;
  render::HoverOptions o;
  o.clutter = 20;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const auto frame = r.render(render::hover_scene(seed, o), nullptr);
    const auto& c = det.detect(view(frame, PixelFormat::BayerRggb)).counters;
    CHECK(c.regions == c.rejected_border + c.rejected_size + c.rejected_aspect + c.rejected_fill +
                           c.rejected_contrast + c.rejected_roundness + c.round_regions +
                           c.ragged_regions);
    CHECK(c.cells_classified >= c.probes);
  }
}
