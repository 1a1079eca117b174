// Camera renderer: determinism, ground truth against the camera model and against the
// rendered image itself, sensor noise statistics, Bayer phases, motion blur, visibility.
#include <catch2/catch.hpp>
#include <cmath>

#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"
#include "tandem/render/sphere_projection.hpp"

using namespace tandem;
using render::Renderer;
using render::Scene;

namespace {

// Balls placed directly in the camera frame: the camera is the world frame, the leader
// and pattern frames too; no room, hull, clutter, noise, blur or shading.
Scene bare_scene(const Eigen::Vector3d& left, const Eigen::Vector3d& middle,
                 const Eigen::Vector3d& right) {
  Scene s;
  s.pattern.left = left;
  s.pattern.middle = middle;
  s.pattern.right = right;
  s.pattern.leader_from_pattern = Eigen::Isometry3d::Identity();
  s.show_hull = false;
  s.show_room = false;
  s.clutter.count = 0;
  s.lighting.ambient = 1.0;
  s.lighting.diffuse = 0.0;
  s.lighting.ball_specular = 0.0;
  s.sensor.psf_sigma_px = 0;
  s.sensor.read_noise_dn10 = 0;
  s.sensor.photon_noise = false;
  s.sensor.column_fpn_dn10 = 0;
  s.sensor.dark_dn10 = 0;
  return s;
}

struct Blob {
  double sum = 0, cx = 0, cy = 0, xx = 0, yy = 0;
};
// Centroid and second moments of one radiance plane inside a pixel rectangle.
Blob blob(const std::vector<float>& plane, int w, const Eigen::Vector4d& box, int margin) {
  Blob b;
  for (int y = int(box[1]) - margin; y <= int(box[3]) + margin; ++y) {
    for (int x = int(box[0]) - margin; x <= int(box[2]) + margin; ++x) {
      const double v = plane[size_t(y) * size_t(w) + size_t(x)];
      b.sum += v;
      b.cx += v * x;
      b.cy += v * y;
      b.xx += v * x * x;
      b.yy += v * y * y;
    }
  }
  b.cx /= b.sum;
  b.cy /= b.sum;
  b.xx = b.xx / b.sum - b.cx * b.cx;
  b.yy = b.yy / b.sum - b.cy * b.cy;
  return b;
}

}  // namespace

TEST_CASE("rendering is deterministic per seed and differs between seeds", "[render]") {
  render::HoverOptions o;
  const Scene s = render::hover_scene(7, o);
  Renderer r1, r2;
  render::GroundTruth t1, t2;
  const auto a = r1.render(s, &t1);
  const auto b = r2.render(s, &t2);
  const auto c = r1.render(s, nullptr);  // the same renderer again
  CHECK(a == b);
  CHECK(a == c);
  CHECK(render::to_json(t1) == render::to_json(t2));
  Scene s2 = s;
  s2.seed = 8;
  CHECK(r1.render(s2, nullptr) != a);
  CHECK(Renderer::frame_bytes(s) == 640u * 480u);
}

TEST_CASE("ground truth: projected centres are CameraModel::project, silhouettes match the image",
          "[render]") {
  // The reference camera with its distortion; balls up to ~25 degrees off axis.
  const Scene s = bare_scene({-0.18, -0.12, 0.5}, {0.02, 0.01, 0.8}, {0.25, 0.15, 0.6});
  Renderer r;
  render::GroundTruth t;
  r.render(s, &t);
  const Eigen::Vector3d cs[3] = {s.pattern.left, s.pattern.middle, s.pattern.right};
  for (int i = 0; i < 3; ++i) {
    const auto& b = t.balls[size_t(i)];
    INFO("ball " << b.name);
    Eigen::Vector2d p;
    REQUIRE(s.camera.project(cs[i], &p));
    CHECK((b.centre_px - p).norm() < 1e-9);
    CHECK(b.visible);
    CHECK(b.unoccluded_fraction == Approx(1.0));
    // No motion: the exposure centroid is the silhouette centroid.
    CHECK((b.exposure_centroid_px - b.silhouette_centroid_px).norm() < 1e-9);
    // The rendered blob (uniform radiance, no blur) has the silhouette's centroid and area.
    const Blob m = blob(r.radiance(0), 640, b.bbox_px, 3);
    const double peak = s.sensor.electrons_per_s * s.sensor.channel_gain[0] * s.ball_albedo[0];
    CHECK(m.sum / peak == Approx(M_PI * b.radius_px * b.radius_px).epsilon(0.002));
    CHECK(std::hypot(m.cx - b.silhouette_centroid_px.x(), m.cy - b.silhouette_centroid_px.y()) <
          0.02);
  }
}

TEST_CASE("ground truth: the sphere-centre bias of the image, pinhole and with the lens",
          "[render]") {
  // Pinhole: the silhouette lies outward of the projected centre by the law of vision.md
  // 5.5 (f rho^2 tan theta sec^2 theta). With the reference lens (k1 = -0.36) the barrel
  // squeezes the outer side of each ball more than the inner side, which pulls the
  // centroid back inwards: the two effects nearly cancel (documented in docs/vision.md).
  const Eigen::Vector3d cs[3] = {{-0.18, -0.12, 0.5}, {0.02, 0.01, 0.8}, {0.25, 0.15, 0.6}};
  Scene s = bare_scene(cs[0], cs[1], cs[2]);
  const Eigen::Vector2d principal(319.5, 239.5);
  for (bool lens : {false, true}) {
    s.camera = lens ? camera::CameraModel::reference() : camera::CameraModel({}, {});
    Renderer r;
    render::GroundTruth t;
    r.render(s, &t);
    for (int i = 0; i < 3; ++i) {
      const auto& b = t.balls[size_t(i)];
      INFO((lens ? "lens" : "pinhole") << " ball " << b.name);
      const Eigen::Vector2d bias = b.silhouette_centroid_px - b.centre_px;
      const double theta = std::acos(cs[i].normalized().z());
      const double law = 600 * render::ellipse_centre_bias_normalized(theta, 0.02, cs[i].norm());
      const Blob m = blob(r.radiance(0), 640, b.bbox_px, 3);
      CHECK(std::hypot(m.cx - b.silhouette_centroid_px.x(), m.cy - b.silhouette_centroid_px.y()) <
            0.02);
      if (!lens) {
        // Area centroid vs ellipse centre differ only through the pinhole's own stretch.
        CHECK(bias.dot((b.centre_px - principal).normalized()) == Approx(law).epsilon(0.1));
        CHECK((b.ellipse_centre_px - b.centre_px).norm() == Approx(law).epsilon(1e-6));
      } else {
        CHECK(bias.norm() < 0.3 * law + 0.02);
      }
    }
  }
}

TEST_CASE("ground truth: the relative pose and its paper-frame form", "[render]") {
  Scene s;
  render::RelativePose p;
  p.follower_in_pattern_m = {1.6, 0.05, -0.03};
  p.relative_yaw_rad = 0.1;
  render::set_relative_pose(&s, p, geometry::CameraMount::paper_vertical());
  render::GroundTruth t;
  Renderer().render(s, &t);
  CHECK((t.follower_in_pattern_m - p.follower_in_pattern_m).norm() < 1e-12);
  CHECK(t.relative_yaw_rad == Approx(0.1));
  // The camera sits 10 cm ahead of the follower's centre, along its heading (yaw 0.1 rad
  // to the right; pattern x points backwards, y to the right).
  CHECK((t.camera_in_pattern_m -
         Eigen::Vector3d(1.6 - 0.1 * std::cos(0.1), 0.05 + 0.1 * std::sin(0.1), -0.03))
            .norm() < 1e-9);
  // camera_from_pattern maps each ball to the camera-frame centre the truth reports.
  CHECK((t.camera_from_pattern * s.pattern.left - t.balls[0].centre_camera_m).norm() < 1e-12);
  const auto j = render::to_json(t);
  CHECK(j["pose"]["follower_in_paper_m"][2].get<double>() == Approx(0.03));
  CHECK(j["balls"].size() == 3);
}

TEST_CASE("motion blur: the blob is the exposure average of the moving silhouette", "[render]") {
  Scene s = bare_scene({-0.05, 0.0, 1.0}, {0.0, 0.0, 1.0}, {0.05, 0.0, 1.0});
  s.pattern.left = {-0.15, -0.1, 1.0};
  s.pattern.right = {0.15, 0.1, 1.0};
  s.leader_twist.linear_m_s = {1.0, 0.5, 0.0};  // 1.1 m/s at 1 m: ~6.7 px in 10 ms
  s.sensor.exposure_s = 0.01;
  Renderer r;
  render::GroundTruth t;
  r.render(s, &t);
  CHECK(t.motion_blur_px == Approx(600 * 0.01 * std::hypot(1.0, 0.5)).epsilon(0.05));
  CHECK(t.subframes >= 12);  // a sub-frame per half pixel of motion
  const auto& b = t.balls[1];
  const Blob m = blob(r.radiance(0), 640, b.bbox_px, 3);
  CHECK(std::hypot(m.cx - b.exposure_centroid_px.x(), m.cy - b.exposure_centroid_px.y()) < 0.05);
  // Along the motion the blob is longer: its variance grows by that of the S sub-frame
  // positions spread evenly over the exposure, L^2 (S^2 - 1) / (12 S^2).
  Scene still = s;
  still.leader_twist = {};
  r.render(still, nullptr);
  const Blob m0 = blob(r.radiance(0), 640, b.bbox_px, 3);
  const double lx = 600 * 0.01 * 1.0;
  const double n = t.subframes;
  CHECK(m.xx - m0.xx == Approx(lx * lx * (n * n - 1) / (12 * n * n)).epsilon(0.02));
}

TEST_CASE("visibility: an occluded ball and a ball out of the image are flagged", "[render]") {
  // The middle ball hides half of the right one; the left one is outside the image.
  Scene s = bare_scene({-1.0, 0.0, 0.5}, {0.0, 0.0, 0.6}, {0.02, 0.0, 0.9});
  render::GroundTruth t;
  Renderer().render(s, &t);
  CHECK_FALSE(t.balls[0].in_image);
  CHECK_FALSE(t.balls[0].visible);
  CHECK(t.balls[1].visible);
  CHECK(t.balls[2].in_image);
  CHECK(t.balls[2].unoccluded_fraction < 0.9);
  CHECK_FALSE(t.balls[2].visible);
  CHECK(t.visible_balls() == 1);
}

TEST_CASE("sensor: mean and noise of a flat field follow the photon + read noise model",
          "[render]") {
  Scene s = bare_scene({0, 0, -1}, {0, 0, -1}, {0, 0, -1});  // balls behind the camera
  s.show_pattern = false;
  render::ClutterObject wall;  // a grey card filling the view
  wall.shape = render::ClutterShape::Rectangle;
  wall.centre_world = {0, 0, 2.0};
  wall.normal_world = {0, 0, -1};
  wall.u_world = {1, 0, 0};
  wall.size_u_m = wall.size_v_m = 5.0;
  wall.albedo = {0.5, 0.5, 0.5};
  s.extra_clutter = {wall};
  s.sensor.read_noise_dn10 = 2.0;
  s.sensor.photon_noise = true;
  s.sensor.dark_dn10 = 8.0;
  const auto frame = Renderer().render(s, nullptr);
  // Green pixels of RGGB: (x + y) odd.
  const double ne = s.sensor.electrons_per_s * 0.5 * s.sensor.exposure_s;  // green gain 1
  const double mean10 = ne / s.sensor.electrons_per_dn10 + s.sensor.dark_dn10;
  const double var10 = ne / (s.sensor.electrons_per_dn10 * s.sensor.electrons_per_dn10) + 4.0;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = (y + 1) & 1; x < 640; x += 2) {
      const double v = frame[size_t(y) * 640 + size_t(x)];
      sum += v;
      sum2 += v * v;
      ++n;
    }
  }
  const double mean8 = sum / n, var8 = sum2 / n - mean8 * mean8;
  // 8-bit = floor(DN10 / 4): mean shifts by -3/8, variance adds the 1/12 of the rounding.
  CHECK(mean8 == Approx(mean10 / 4 - 0.375).margin(0.05));
  CHECK(var8 == Approx(var10 / 16 + 1.0 / 12).epsilon(0.05));
}

TEST_CASE("sensor: the column fixed-pattern noise is fixed per sensor, not per frame", "[render]") {
  Scene s = bare_scene({0, 0, -1}, {0, 0, -1}, {0, 0, -1});
  s.show_pattern = false;
  s.sensor.column_fpn_dn10 = 8.0;  // 2 DN8: visible over the rounding
  s.sensor.dark_dn10 = 40.0;
  Renderer r;
  auto column_means = [&](uint64_t seed) {
    s.seed = seed;
    const auto f = r.render(s, nullptr);
    std::vector<double> m(640, 0.0);
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x)
        m[size_t(x)] += f[size_t(y) * 640 + size_t(x)] / 480.0;
    return m;
  };
  const auto a = column_means(1), b = column_means(2);
  double sd = 0, diff = 0, mean = 0;
  for (double v : a)
    mean += v / 640;
  for (int x = 0; x < 640; ++x) {
    sd += (a[size_t(x)] - mean) * (a[size_t(x)] - mean) / 640;
    diff = std::max(diff, std::fabs(a[size_t(x)] - b[size_t(x)]));
  }
  CHECK(std::sqrt(sd) == Approx(2.0).epsilon(0.2));
  CHECK(diff < 0.2);  // the same columns in a frame with other temporal noise
}

TEST_CASE("Bayer phases: each mosaic samples the right channel, YUYV is 2 bytes a pixel",
          "[render]") {
  Scene s = bare_scene({0, 0, -1}, {0, 0, -1}, {0, 0, -1});
  s.show_pattern = false;
  render::ClutterObject card;
  card.shape = render::ClutterShape::Rectangle;
  card.centre_world = {0, 0, 1.0};
  card.normal_world = {0, 0, -1};
  card.u_world = {1, 0, 0};
  card.size_u_m = card.size_v_m = 3.0;
  card.albedo = {0.9, 0.05, 0.30};  // R bright, G dark, B in between
  s.extra_clutter = {card};
  for (auto f : {vision::PixelFormat::BayerRggb, vision::PixelFormat::BayerGrbg,
                 vision::PixelFormat::BayerGbrg, vision::PixelFormat::BayerBggr}) {
    s.sensor.format = f;
    const auto frame = Renderer().render(s, nullptr);
    INFO(vision::to_string(f));
    for (int y = 200; y < 202; ++y) {
      for (int x = 300; x < 302; ++x) {
        const int v = frame[size_t(y) * 640 + size_t(x)];
        switch (vision::bayer_channel(f, x, y)) {
          case 0:
            CHECK(v > 80);
            break;  // 0.9 * 0.75 of nominal: 101 DN
          case 1:
            CHECK(v < 15);
            break;  // 8 DN
          default:
            CHECK((v > 20 && v < 45));
            break;  // 29 DN
        }
      }
    }
  }
  s.sensor.format = vision::PixelFormat::Yuyv;
  CHECK(Renderer::frame_bytes(s) == 640u * 480u * 2u);
  const auto yuyv = Renderer().render(s, nullptr);
  CHECK(yuyv.size() == 640u * 480u * 2u);
  CHECK(yuyv[(240 * 640 + 320) * 2 + 3] > 160);  // V (Cr) high for red
  std::vector<uint8_t> wrong(10);
  CHECK_THROWS_AS(Renderer().render(s, wrong.data(), wrong.size()), std::invalid_argument);
}

TEST_CASE("hover scenes keep all three balls in the image and the clutter off the leader",
          "[render]") {
  Renderer r;
  for (double d : {0.5, 1.6, 3.0}) {
    render::HoverOptions o;
    o.distance_m = d;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      render::GroundTruth t;
      r.render(render::hover_scene(seed, o), &t);
      INFO("distance " << d << " seed " << seed);
      CHECK(t.visible_balls() == 3);
      CHECK(t.follower_in_pattern_m.x() == Approx(d));
    }
  }
  // A sequence moves smoothly: ball centres change by a pixel or two per frame at 60 Hz.
  render::HoverOptions o;
  const render::HoverSequence seq(3, o);
  render::GroundTruth a, b;
  r.render(seq.frame(10), &a);
  r.render(seq.frame(11), &b);
  CHECK((a.balls[1].centre_px - b.balls[1].centre_px).norm() < 3.0);
  CHECK((a.balls[1].centre_px - b.balls[1].centre_px).norm() > 0.0);
}
