// FramePipeline on rendered frames: one FrameStatus per frame, the pose against the
// renderer's truth, history and tracking; Follower on frames: states, commands, CSV.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "tandem/follower/follower.hpp"
#include "tandem/pose/relative_pose.hpp"
#include "tandem/render/renderer.hpp"
#include "tandem/render/scenarios.hpp"

using namespace tandem;
using namespace tandem::follower;

namespace {
constexpr int kW = 640, kH = 480;

struct Frames {
  render::Renderer renderer;
  std::vector<uint8_t> pixels = std::vector<uint8_t>(size_t(kW) * kH);
  render::GroundTruth truth;
  vision::ImageView render(const render::Scene& s) {
    truth = renderer.render(s, pixels.data(), pixels.size());
    return {pixels.data(), kW, kH, kW, s.sensor.format};
  }
};

uint64_t at_60hz(int i) {
  return uint64_t(std::llround(i * 1e6 / 60));
}

// The pattern origin's azimuth in the follower body, from the renderer's truth.
double true_bearing(const render::GroundTruth& t, const geometry::CameraMount& mount) {
  const Eigen::Vector3d p =
      mount.body_from_camera * t.camera_from_pattern * Eigen::Vector3d::Zero();
  return std::atan2(p.y(), p.x());
}
}  // namespace

TEST_CASE("pipeline: a hover sequence gives Ok poses at the truth, tracked, with history",
          "[follower][pipeline]") {
  Frames f;
  const PipelineConfig config;
  FramePipeline pipeline(config);
  const render::HoverSequence seq(11, render::HoverOptions{});
  int ok = 0, tracked = 0, with_history = 0;
  double worst_m = 0, worst_bearing = 0;
  for (int i = 0; i < 60; ++i) {
    const FramePipelineResult& r = pipeline.process(f.render(seq.frame(i)), at_60hz(i));
    CHECK(r.capture_us == at_60hz(i));
    if (r.status != FrameStatus::Ok) continue;
    ++ok;
    tracked += r.detection.tracked;
    with_history += r.had_history;
    worst_m = std::max(worst_m, (r.follower_in_pattern_m - f.truth.follower_in_pattern_m).norm());
    worst_bearing =
        std::max(worst_bearing, std::fabs(r.bearing_rad - true_bearing(f.truth, config.mount)));
    CHECK(r.relative_yaw_rad == Catch::Detail::Approx(f.truth.relative_yaw_rad).margin(0.02));
  }
  CHECK(ok >= 59);
  CHECK(tracked >= 55);
  CHECK(with_history >= 55);
  CHECK(worst_m < 0.05);
  CHECK(worst_bearing < 0.005);
}

TEST_CASE("pipeline: statuses without a pose", "[follower][pipeline]") {
  Frames f;
  FramePipeline pipeline{PipelineConfig{}};
  render::HoverOptions empty;
  empty.pattern = false;
  empty.clutter = 0;
  CHECK(pipeline.process(f.render(render::hover_scene(3, empty)), 0).status ==
        FrameStatus::NoMarkers);
  const vision::ImageView wrong{f.pixels.data(), 320, 240, 320, vision::PixelFormat::BayerRggb};
  const FramePipelineResult& inv = pipeline.process(wrong, 1);
  CHECK(inv.status == FrameStatus::InvalidFrame);
  CHECK_FALSE(inv.pose_ran);
  // Two of the three balls: a detection of two markers, no pose.
  vision::Detection two = pipeline.detect(f.render(render::hover_scene(4, render::HoverOptions{})));
  REQUIRE(two.count == 3);
  two.count = 2;
  two.status = vision::DetectionStatus::TooFew;
  CHECK(pipeline.solve(two, 2).status == FrameStatus::TooFewMarkers);
  vision::Detection doubt = two;  // the same three balls, but in doubt
  doubt.count = 3;
  doubt.status = vision::DetectionStatus::Ambiguous;
  const FramePipelineResult& amb = pipeline.solve(doubt, 3);
  CHECK(amb.pose_ran);
  CHECK(amb.status == FrameStatus::AmbiguousMarkers);
  // Three markers no rigid pattern can produce: no pose.
  vision::Detection bad = doubt;
  bad.status = vision::DetectionStatus::Ok;
  bad.markers[0].x_px = bad.markers[2].x_px;
  bad.markers[0].y_px = bad.markers[2].y_px - 1;
  bad.markers[1].x_px = bad.markers[2].x_px + 200;
  const FramePipelineResult& none = pipeline.solve(bad, 4);
  CHECK((none.status == FrameStatus::NoPose || none.status == FrameStatus::AmbiguousPose));
  CHECK(std::string(to_string(FrameStatus::AmbiguousPose)) == "AmbiguousPose");
}

TEST_CASE("pipeline: process is detect then solve, history needs a recent Ok pose",
          "[follower][pipeline]") {
  Frames f;
  FramePipeline a{PipelineConfig{}}, b{PipelineConfig{}};
  const render::HoverSequence seq(12, render::HoverOptions{});
  for (int i = 0; i < 5; ++i) {
    const vision::ImageView view = f.render(seq.frame(i));
    const FramePipelineResult& ra = a.process(view, at_60hz(i));
    const FramePipelineResult& rb = b.solve(b.detect(view), at_60hz(i));
    REQUIRE(ra.status == FrameStatus::Ok);
    CHECK(ra.follower_in_pattern_m == rb.follower_in_pattern_m);
    CHECK(ra.had_history == (i > 0));
  }
  // A frame 200 ms after the last: the previous pose is too old to use.
  CHECK_FALSE(a.process(f.render(seq.frame(17)), at_60hz(4) + 200000).had_history);
  a.reset();
  CHECK_FALSE(a.process(f.render(seq.frame(18)), at_60hz(18)).had_history);
  PipelineConfig no_history;
  no_history.use_history = false;
  FramePipeline c(no_history);
  c.process(f.render(seq.frame(0)), 0);
  CHECK_FALSE(c.process(f.render(seq.frame(1)), at_60hz(1)).had_history);
}

TEST_CASE("pipeline: odd frame sizes are refused", "[follower][pipeline]") {
  PipelineConfig c;
  camera::Intrinsics k;
  k.width = 641;
  c.camera = camera::CameraModel(k, {});
  CHECK_THROWS_WITH(FramePipeline(c), Catch::Contains("641x480 must be even"));
}

TEST_CASE("follower: a frame before the first command does not swallow the flat trim",
          "[follower][pipeline]") {
  // The runtime processes a frame (whose record previews the command) before it sends:
  // the FlatTrim must still be the first Command sent after Start.
  Follower follower{FollowerConfig{}};
  follower.on_operator(OperatorCommand::Start, 0);
  PoseMeasurement m;
  m.status = FrameStatus::TooFewMarkers;
  m.capture_us = 500;
  const FrameRecord& rec = follower.on_measurement(m, 1000);
  CHECK(rec.command.mode == msg::CommandMode::FlatTrim);  // the preview
  CHECK(follower.command(1000)->mode == msg::CommandMode::FlatTrim);
  CHECK(follower.on_measurement(m, 2000).command.mode == msg::CommandMode::TakeOff);
  CHECK(follower.command(2000)->mode == msg::CommandMode::TakeOff);
}

TEST_CASE("follower on frames: take-off, acquire, follow with the right signs, hover on loss, CSV",
          "[follower][pipeline]") {
  Frames f;
  FollowerConfig cfg;
  // The follower sits 0.3 m too far back and 0.3 m right of this setpoint.
  cfg.controller.setpoint_m = {1.3, -0.3, 0.0};
  Follower follower(cfg);
  CHECK_FALSE(follower.command(0).has_value());  // idle: nothing to send
  follower.on_operator(OperatorCommand::Start, 0);
  // Flat trim once on the ground, then take-off until the drone flies.
  CHECK(follower.command(1000)->mode == msg::CommandMode::FlatTrim);
  CHECK(follower.command(2000)->mode == msg::CommandMode::TakeOff);
  CHECK(follower.command(3000)->mode == msg::CommandMode::TakeOff);
  msg::NavState nav;
  nav.flags.set(msg::NavFlags::kFlying, true);
  nav.ctrl_state = msg::CtrlState::Hovering;
  follower.on_navstate(nav, 5000000);
  CHECK(follower.state() == FollowerState::Acquire);
  CHECK(follower.command(5000000)->mode == msg::CommandMode::Hover);

  const render::HoverSequence seq(13, render::HoverOptions{});
  std::string csv = csv_header();
  const size_t columns = size_t(std::count(csv.begin(), csv.end(), ',')) + 1;
  uint64_t t = 5000000;
  for (int i = 0; i < 60; ++i, t += 16667) {
    if (i % 3 == 0) follower.on_navstate(nav, t);
    const FrameRecord& rec = follower.on_frame(f.render(seq.frame(i)), t, t + 4000);
    append_csv_row(rec, &csv);
    if (i < 20) continue;
    REQUIRE(rec.state == FollowerState::Follow);
    REQUIRE(rec.command_sent);
    CHECK(rec.command.mode == msg::CommandMode::Move);
    CHECK(rec.command.roll.to_double() < -0.1);   // roll left
    CHECK(rec.command.pitch.to_double() < -0.1);  // nose down: forward
    CHECK(rec.latency_ms == Catch::Detail::Approx(4.0));
  }
  // Between frames the last command stands while its pose is fresh, then hover.
  CHECK(follower.command(t + 50000)->mode == msg::CommandMode::Move);
  render::HoverOptions gone;
  gone.pattern = false;
  for (int i = 0; i < 8; ++i, t += 16667) {
    follower.on_navstate(nav, t);
    const FrameRecord& rec =
        follower.on_frame(f.render(render::hover_scene(20 + uint64_t(i), gone)), t, t + 4000);
    append_csv_row(rec, &csv);
    CHECK_FALSE(rec.pose_valid);
  }
  CHECK(follower.state() == FollowerState::Lost);
  CHECK(follower.command(t)->mode == msg::CommandMode::Hover);
  // Every row has the header's columns.
  size_t start = 0, rows = 0;
  while (start < csv.size()) {
    const size_t end = csv.find('\n', start);
    CHECK(size_t(std::count(csv.begin() + long(start), csv.begin() + long(end), ',')) + 1 ==
          columns);
    start = end + 1;
    ++rows;
  }
  CHECK(rows == 1 + 60 + 8);
  CHECK(csv.find(",Lost,") != std::string::npos);
}

TEST_CASE("follower: gravity from NavState is the scene's, decides upright, and goes stale",
          "[follower][pipeline]") {
  Frames f;
  render::Scene scene = render::hover_scene(5, render::HoverOptions{});
  render::RelativePose pose;
  pose.follower_roll_rad = 0.15;  // a follower banking and pitching more than it flies
  pose.follower_pitch_rad = -0.12;
  const FollowerConfig cfg;
  render::set_relative_pose(&scene, pose, cfg.pipeline.mount);
  const vision::ImageView frame = f.render(scene);
  const Eigen::Vector3d down_cam = render::down_in_camera(scene);
  msg::NavState nav;
  nav.roll_mrad = Milliradians16::from_double(150);
  nav.pitch_mrad = Milliradians16::from_double(-120);

  Follower follower(cfg);
  CHECK_FALSE(follower.imu_gravity_camera(1000000).has_value());  // no NavState yet
  follower.on_navstate(nav, 1000000);
  const std::optional<Eigen::Vector3d> g = follower.imu_gravity_camera(1010000);
  REQUIRE(g.has_value());
  CHECK(std::acos(std::clamp(g->dot(down_cam), -1.0, 1.0)) < 0.002);  // rad: mrad rounding
  CHECK(follower.on_frame(frame, 1010000, 1014000).status == FrameStatus::Ok);

  // An IMU that claims a 60 deg bank: the real pattern is no longer upright.
  Follower wrong(cfg);
  nav.roll_mrad = Milliradians16::from_double(1047);
  wrong.on_navstate(nav, 1000000);
  CHECK(wrong.on_frame(frame, 1010000, 1014000).status != FrameStatus::Ok);
  // The same NavState 150 ms before the capture is stale: the mount's up decides.
  CHECK_FALSE(wrong.imu_gravity_camera(1150000).has_value());
  CHECK(wrong.on_frame(frame, 1150000, 1154000).status == FrameStatus::Ok);

  FollowerConfig off = cfg;
  off.pipeline.use_imu_gravity = false;
  Follower mount_up(off);
  mount_up.on_navstate(nav, 1000000);
  CHECK_FALSE(mount_up.imu_gravity_camera(1010000).has_value());
  CHECK(mount_up.on_frame(frame, 1010000, 1014000).status == FrameStatus::Ok);
}
