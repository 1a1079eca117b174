// PoseEstimator on synthetic pixel centres through the distorted reference camera:
// exactness and frames without noise, the sphere-bias correction, accuracy under noise,
// correspondences, ambiguity flags, temporal continuity, tracking, bad input.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "tandem/pose/pose_estimator.hpp"
#include "tandem/pose/synthetic_scenes.hpp"

using namespace tandem;
using namespace tandem::pose;

namespace {

const camera::CameraModel kCamera = camera::CameraModel::reference();
const geometry::MarkerPattern kPattern = geometry::MarkerPattern::paper();
const geometry::CameraMount kMount = geometry::CameraMount::paper_vertical();

// The follower keeping the leader in view: relative yaw within 15 degrees.
synthetic::OperatingRange following() {
  synthetic::OperatingRange r;
  r.max_relative_yaw_rad = 15.0 * M_PI / 180;
  return r;
}

PoseEstimatorConfig no_bias() {
  PoseEstimatorConfig c;
  c.correct_sphere_bias = false;
  return c;
}

// Noise-free input: the projections of the ball centres (what P3P wants).
PoseInput centres_of(const synthetic::Scene& s) {
  PoseInput in;
  for (int i = 0; i < 3; ++i)
    in.markers[i] = {s.pixels[i], s.radius_px[i]};
  return in;
}

double rotation_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::acos(std::clamp(0.5 * ((a.transpose() * b).trace() - 1), -1.0, 1.0)) * 180 / M_PI;
}

double truth_yaw(const synthetic::Scene& s) {
  const Eigen::Matrix3d lf = s.world_from_leader.transpose() * s.world_from_follower;
  return std::atan2(lf(1, 0), lf(0, 0));
}

// A pose from the selected candidate is "wrong" if it is not the truth's solution: far
// off in rotation (the alternatives are tilted by > 50 degrees).
bool wrong_pick(const PoseEstimate& e, const synthetic::Scene& s) {
  return rotation_deg(e.pose.camera_from_pattern.linear(), s.camera_from_pattern.linear()) > 30;
}

}  // namespace

TEST_CASE("the y order of the balls follows from the mount", "[pose][estimator]") {
  const PoseEstimator est(kCamera, kPattern, kMount);
  // Rolled camera: image y = body left, so the leader's right ball has the smallest y.
  CHECK(est.ball_by_ascending_y() == std::array<int, 3>{2, 1, 0});
  geometry::CameraMount down;  // looking down (optical axis = body z): cannot see it
  down.body_from_camera.linear() << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  CHECK_THROWS_AS(PoseEstimator(kCamera, kPattern, down), std::invalid_argument);
}

TEST_CASE("noise-free pixels through the distorted lens: exact pose in both frames",
          "[pose][estimator]") {
  const PoseEstimator est(kCamera, kPattern, kMount, no_bias());
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, following(), 61);
  int ok = 0, ambiguous = 0, none = 0, wrong = 0, cases = 0;
  double worst_m = 0, worst_yaw = 0;
  for (int c = 0; c < 20000; ++c, ++cases) {
    const synthetic::Scene s = gen.next();
    PoseInput in = centres_of(s);
    std::shuffle(in.markers.begin(), in.markers.end(), gen.rng());  // detector order is arbitrary
    const PoseEstimate e = est.estimate(in);
    ok += e.status == PoseStatus::Ok;
    ambiguous += e.status == PoseStatus::Ambiguous;
    none += e.status == PoseStatus::NoSolution;
    if (e.status != PoseStatus::Ok) continue;
    wrong += wrong_pick(e, s);
    const Eigen::Isometry3d truth_pf =
        s.camera_from_pattern.inverse() * kMount.body_from_camera.inverse();
    worst_m = std::max(worst_m, (e.pose.follower_in_pattern_m - truth_pf.translation()).norm());
    worst_yaw = std::max(worst_yaw, std::fabs(e.pose.relative_yaw_rad - truth_yaw(s)));
    // The paper's frame is the pattern frame with z negated.
    CHECK(e.pose.follower_in_paper_m.x() == e.pose.follower_in_pattern_m.x());
    CHECK(e.pose.follower_in_paper_m.y() == e.pose.follower_in_pattern_m.y());
    CHECK(e.pose.follower_in_paper_m.z() == -e.pose.follower_in_pattern_m.z());
    CHECK(e.pose.follower_in_pattern_m.x() > 0);  // behind the leader
  }
  std::printf(
      "estimator, noise-free: ok %d ambiguous %d none %d wrong %d of %d; worst %.2g m, yaw %.2g "
      "rad\n",
      ok, ambiguous, none, wrong, cases, worst_m, worst_yaw);
  CHECK(wrong == 0);
  CHECK(none == 0);
  CHECK(ok >= 0.93 * cases);  // the rest: poses beyond the sort's trusted azimuth, flagged
  CHECK(worst_m < 1e-9);
  CHECK(worst_yaw < 1e-9);
}

TEST_CASE("sphere-bias correction on bounding-box centres of the balls' images",
          "[pose][estimator][sphere]") {
  // Close range, where the bias is largest (0.4 px at 0.5 m, 20 degrees off axis). The
  // input is the sampled silhouette's bounding-box centre through the distorted lens.
  synthetic::OperatingRange close = following();
  close.max_distance_m = 1.5;
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, close, 62);
  const PoseEstimator with(kCamera, kPattern, kMount);
  const PoseEstimator without(kCamera, kPattern, kMount, no_bias());
  std::vector<double> err_with, err_without, err_pinhole;
  for (int c = 0; c < 2000; ++c) {
    const synthetic::Scene s = gen.next();
    PoseInput in, pinhole_corrected;
    for (int i = 0; i < 3; ++i) {
      in.markers[i] = {synthetic::blob_centre_px(kCamera, s.centres_cam[i], kPattern.ball_radius_m),
                       s.radius_px[i]};
      // The pinhole formula applied in the undistorted plane, even with the true depths.
      Eigen::Vector2d n;
      REQUIRE(kCamera.undistort(kCamera.pixel_to_normalized(in.markers[i].centre_px), &n));
      const double rho = std::asin(kPattern.ball_radius_m / s.centres_cam[i].norm());
      pinhole_corrected.markers[i] = {
          kCamera.normalized_to_pixel(kCamera.distort(sphere_centre_from_image_centre(n, rho))),
          s.radius_px[i]};
    }
    const PoseEstimate a = with.estimate(in), b = without.estimate(in);
    const PoseEstimate p = without.estimate(pinhole_corrected);
    if (a.status != PoseStatus::Ok || b.status != PoseStatus::Ok || p.status != PoseStatus::Ok)
      continue;
    const Eigen::Vector3d truth = s.camera_from_pattern.inverse().translation();
    err_with.push_back((a.pose.camera_in_pattern_m - truth).norm());
    err_without.push_back((b.pose.camera_in_pattern_m - truth).norm());
    err_pinhole.push_back((p.pose.camera_in_pattern_m - truth).norm());
  }
  REQUIRE(err_with.size() > 1500);
  std::sort(err_with.begin(), err_with.end());
  std::sort(err_without.begin(), err_without.end());
  std::sort(err_pinhole.begin(), err_pinhole.end());
  const size_t n = err_with.size();
  std::printf(
      "sphere bias, 0.3-1.5 m, bbox centres: camera position error median %.3g / %.3g / %.3g mm, "
      "p90 %.3g / %.3g / %.3g mm (lens-aware correction / none / pinhole formula)\n",
      1e3 * err_with[n / 2], 1e3 * err_without[n / 2], 1e3 * err_pinhole[n / 2],
      1e3 * err_with[n * 9 / 10], 1e3 * err_without[n * 9 / 10], 1e3 * err_pinhole[n * 9 / 10]);
  CHECK(err_with[n / 2] < 0.2 * err_without[n / 2]);
  CHECK(err_with[n * 9 / 10] < 0.2 * err_without[n * 9 / 10]);
  // Through the barrel lens the pinhole formula over-corrects: worse than nothing.
  CHECK(err_pinhole[n / 2] > err_without[n / 2]);
}

TEST_CASE("pixel noise: the paper's hover 1.6 m behind, error scales with the noise",
          "[pose][estimator]") {
  // Table I setting: hovering 1.6 m behind the pattern with small relative motion.
  synthetic::OperatingRange hover;
  hover.min_distance_m = 1.5, hover.max_distance_m = 1.7;
  hover.max_leader_tilt_rad = hover.max_follower_tilt_rad = 5.0 * M_PI / 180;
  hover.max_relative_yaw_rad = 5.0 * M_PI / 180;
  const PoseEstimator est(kCamera, kPattern, kMount, no_bias());
  double rmse_at[2] = {0, 0};
  const double sigmas[2] = {0.5, 0.25};
  for (int k = 0; k < 2; ++k) {
    synthetic::SceneGenerator gen(kCamera, kPattern, kMount, hover, 63);
    std::normal_distribution<double> noise(0, sigmas[k]);
    Eigen::Vector3d sq = Eigen::Vector3d::Zero();
    int n = 0, wrong = 0, flagged = 0;
    for (int c = 0; c < 5000; ++c) {
      const synthetic::Scene s = gen.next();
      PoseInput in = centres_of(s);
      for (auto& m : in.markers)
        m.centre_px += Eigen::Vector2d(noise(gen.rng()), noise(gen.rng()));
      in.gravity_cam = s.gravity_cam;
      const PoseEstimate e = est.estimate(in);
      if (e.status != PoseStatus::Ok) {
        ++flagged;
        continue;
      }
      wrong += wrong_pick(e, s);
      const Eigen::Isometry3d truth =
          s.camera_from_pattern.inverse() * kMount.body_from_camera.inverse();
      sq += (e.pose.follower_in_pattern_m - truth.translation()).cwiseAbs2();
      ++n;
    }
    const Eigen::Vector3d rmse = (sq / n).cwiseSqrt();
    rmse_at[k] = rmse.norm();
    std::printf(
        "hover 1.6 m, sigma %.2f px: RMSE x %.2f y %.2f z %.2f cm (%d frames, %d flagged, %d "
        "wrong)\n",
        sigmas[k], 100 * rmse.x(), 100 * rmse.y(), 100 * rmse.z(), n, flagged, wrong);
    CHECK(wrong == 0);
    CHECK(flagged <= 5);
    CHECK(rmse.maxCoeff() < 0.05 * sigmas[k] / 0.5);  // < 5 cm per axis at 0.5 px
  }
  // First-order error propagation: halving the noise halves the error.
  CHECK(rmse_at[1] / rmse_at[0] == Approx(0.5).epsilon(0.15));
}

TEST_CASE("ambiguity is flagged, and resolved by the previous pose",
          "[pose][estimator][continuity]") {
  const PoseEstimator est(kCamera, kPattern, kMount, no_bias());
  // Seen from 40 degrees to the side of the leader's back and 0.8 m above (so that the
  // middle ball's blob clears its neighbour's): beyond the azimuth where the sort by y is
  // trusted, so the swapped orders are solved and also look plausible.
  Eigen::Isometry3d leader_from_follower = Eigen::Isometry3d::Identity();
  const double az = 40.0 * M_PI / 180;
  leader_from_follower.translation() =
      Eigen::Vector3d(-1.6 * std::cos(az), 1.6 * std::sin(az), -0.8);
  // Facing the leader, pitched down 15 degrees to keep it in view.
  leader_from_follower.linear() = synthetic::rpy(0, -15.0 * M_PI / 180, -az);
  Eigen::Isometry3d truth = kMount.body_from_camera.inverse() * leader_from_follower.inverse() *
                            kPattern.leader_from_pattern;
  PoseInput in;
  for (int ball = 0; ball < 3; ++ball) {
    const Eigen::Vector3d p =
        truth * std::array{kPattern.left, kPattern.middle, kPattern.right}[ball];
    REQUIRE(kCamera.project(p, &in.markers[ball].centre_px));
    in.markers[ball].radius_px = 600 * 0.02 / p.norm();
  }
  const PoseEstimate alone = est.estimate(in);
  CHECK(alone.status == PoseStatus::Ambiguous);
  CHECK(alone.plausible_poses >= 2);
  CHECK(std::string(alone.reason).find("correspondence") != std::string::npos);
  // All candidates are there for debugging, the truth among them.
  bool listed = false;
  for (int k = 0; k < alone.candidate_count; ++k) {
    listed =
        listed || (alone.candidates[k].camera_from_pattern.t - truth.translation()).norm() < 1e-9;
  }
  CHECK(listed);
  // The previous frame (2 cm and 1 degree away) makes it unique.
  Eigen::Isometry3d prev = truth;
  prev.translation() += Eigen::Vector3d(0.02, 0, 0);
  prev.linear() =
      prev.linear() * Eigen::AngleAxisd(0.017, Eigen::Vector3d::UnitY()).toRotationMatrix();
  in.previous_camera_from_pattern = prev;
  const PoseEstimate tracked = est.estimate(in);
  CHECK(tracked.status == PoseStatus::Ok);
  CHECK(tracked.predicted_assignment);
  CHECK((tracked.pose.camera_from_pattern.translation() - truth.translation()).norm() < 1e-9);
  CHECK_FALSE(tracked.continuity_break);
}

TEST_CASE("a flight sequence: continuity keeps the right pose through wide azimuths",
          "[pose][estimator][continuity]") {
  // The follower sweeps from 45 degrees left to 45 degrees right of the leader's back
  // and back at 1.2-3 m and 0.3-0.9 m above, 0.3 px noise, 60 Hz; the last accepted
  // pose is fed back with its age. Frames in which two blobs overlap are dropped (the
  // detector cannot separate them).
  const PoseEstimator est(kCamera, kPattern, kMount);
  std::mt19937_64 rng(64);
  std::normal_distribution<double> noise(0, 0.3);
  std::optional<Eigen::Isometry3d> previous;
  int last_ok = 0;
  int ok = 0, ambiguous = 0, none = 0, wrong = 0, frames = 0, dropped = 0, breaks = 0, beyond = 0;
  int decidable = 0, decided = 0;  // frames the sort or a fresh previous pose can decide
  for (int f = 0; f < 7200; ++f) {
    const double t = f / 60.0;
    const double az = 45.0 * M_PI / 180 * std::sin(2 * M_PI * t / 20);
    const double d = 2.1 + 0.9 * std::sin(2 * M_PI * t / 13);
    const double h = 0.6 + 0.3 * std::sin(2 * M_PI * t / 7);
    Eigen::Isometry3d leader_from_follower = Eigen::Isometry3d::Identity();
    leader_from_follower.translation() = Eigen::Vector3d(-d * std::cos(az), d * std::sin(az), -h);
    leader_from_follower.linear() =
        synthetic::rpy(0.05 * std::sin(3 * t), -std::atan2(h, d) + 0.05 * std::cos(2 * t),
                       -az + 0.05 * std::sin(t));
    const Eigen::Isometry3d truth = kMount.body_from_camera.inverse() *
                                    leader_from_follower.inverse() * kPattern.leader_from_pattern;
    PoseInput in;
    bool visible = true;
    for (int ball = 0; ball < 3; ++ball) {
      const Eigen::Vector3d p =
          truth * std::array{kPattern.left, kPattern.middle, kPattern.right}[ball];
      visible = visible && kCamera.project(p, &in.markers[ball].centre_px);
      in.markers[ball].centre_px += Eigen::Vector2d(noise(rng), noise(rng));
      in.markers[ball].radius_px = 600 * 0.02 / p.norm();
    }
    REQUIRE(visible);
    bool overlap = false;
    for (int a = 0; a < 3; ++a) {
      for (int b = a + 1; b < 3; ++b) {
        overlap = overlap || (in.markers[a].centre_px - in.markers[b].centre_px).norm() <
                                 in.markers[a].radius_px + in.markers[b].radius_px + 1;
      }
    }
    if (overlap) {
      ++dropped;
      continue;
    }
    ++frames;
    beyond += std::fabs(az) > 30.0 * M_PI / 180;
    std::shuffle(in.markers.begin(), in.markers.end(), rng);
    in.previous_camera_from_pattern = previous;
    in.previous_age_s = (f - last_ok) / 60.0;
    const PoseEstimate e = est.estimate(in);
    ok += e.status == PoseStatus::Ok;
    ambiguous += e.status == PoseStatus::Ambiguous;
    none += e.status == PoseStatus::NoSolution;
    const bool can_decide =
        std::fabs(az) < 29.0 * M_PI / 180 || (previous && in.previous_age_s < 0.1);
    decidable += can_decide;
    decided += can_decide && e.status == PoseStatus::Ok;
    if (e.status == PoseStatus::Ok) {
      wrong += rotation_deg(e.pose.camera_from_pattern.linear(), truth.linear()) > 30;
      breaks += e.continuity_break;
      previous = e.pose.camera_from_pattern;
      last_ok = f;
    }
  }
  std::printf(
      "sequence: %d frames (%d beyond 30 degrees, %d dropped: blobs overlap), ok %d ambiguous %d "
      "none %d "
      "wrong %d, continuity breaks %d; decidable %d, decided %d\n",
      frames, beyond, dropped, ok, ambiguous, none, wrong, breaks, decidable, decided);
  CHECK(wrong == 0);
  CHECK(beyond > 500);  // the sweep does leave the sort's trusted range
  // After a long dropout beyond the sort's range a frame may stay ambiguous; otherwise
  // every frame is decided.
  CHECK(decided >= 0.995 * decidable);
}

TEST_CASE("tracking mode gives the full search's pose", "[pose][estimator][tracking]") {
  PoseEstimatorConfig cfg;
  cfg.use_tracking = true;
  const PoseEstimator tracking(kCamera, kPattern, kMount, cfg);
  const PoseEstimator full(kCamera, kPattern, kMount);
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, following(), 65);
  int tracked = 0, same = 0, cases = 0;
  for (int c = 0; c < 2000; ++c) {
    const synthetic::Scene s = gen.next();
    PoseInput in = centres_of(s);
    const PoseEstimate a = full.estimate(in);
    if (a.status != PoseStatus::Ok) continue;
    ++cases;
    in.previous_camera_from_pattern = a.pose.camera_from_pattern;
    const PoseEstimate b = tracking.estimate(in);
    tracked += b.tracked;
    same += b.status == PoseStatus::Ok &&
            (b.pose.camera_from_pattern.translation() - a.pose.camera_from_pattern.translation())
                    .norm() < 1e-9;
  }
  CHECK(tracked >= 0.99 * cases);
  CHECK(same == cases);
}

TEST_CASE("bad input: no solution with a reason, never a guess", "[pose][estimator]") {
  const PoseEstimator est(kCamera, kPattern, kMount);
  synthetic::SceneGenerator gen(kCamera, kPattern, kMount, following(), 66);
  const synthetic::Scene s = gen.next();
  PoseInput in = centres_of(s);
  REQUIRE(est.estimate(in).status == PoseStatus::Ok);
  SECTION("non-finite centre") {
    in.markers[1].centre_px.x() = NAN;
    const PoseEstimate e = est.estimate(in);
    CHECK(e.status == PoseStatus::NoSolution);
    CHECK(e.selected == -1);
    CHECK(std::string(e.reason).find("undistort") != std::string::npos);
  }
  SECTION("radii three times too large for any distance P3P allows") {
    for (auto& m : in.markers)
      m.radius_px *= 3;
    const PoseEstimate e = est.estimate(in);
    CHECK(e.status == PoseStatus::NoSolution);
    CHECK(e.candidate_count > 0);  // solved, then rejected: listed for debugging
    for (int k = 0; k < e.candidate_count; ++k)
      CHECK_FALSE(e.candidates[k].radius_ok);
  }
  SECTION("a pattern 6 px across: beyond the 5 m range") {
    in.markers[0].centre_px = {320, 237};
    in.markers[1].centre_px = {321, 240};
    in.markers[2].centre_px = {320, 243};
    for (auto& m : in.markers)
      m.radius_px = 0;  // unknown
    const PoseEstimate e = est.estimate(in);
    CHECK(e.status == PoseStatus::NoSolution);
    REQUIRE(e.candidate_count > 0);
    for (int k = 0; k < e.candidate_count; ++k)
      CHECK_FALSE(e.candidates[k].plausibility.in_range);
  }
  SECTION("a leader tilted 60 degrees against gravity is not upright") {
    synthetic::OperatingRange r = following();
    r.max_leader_tilt_rad = 0;
    synthetic::SceneGenerator g2(kCamera, kPattern, kMount, r, 67);
    synthetic::Scene t = g2.next();
    PoseInput tin = centres_of(t);
    // Gravity 60 degrees away from the pattern's actual up.
    const Eigen::Vector3d up = t.camera_from_pattern.linear().col(2);
    tin.gravity_cam = -(Eigen::AngleAxisd(M_PI / 3, up.unitOrthogonal()) * up);
    const PoseEstimate e = est.estimate(tin);
    bool truth_listed = false;
    for (int k = 0; k < e.candidate_count; ++k) {
      const PoseCandidate& c = e.candidates[k];
      if ((c.camera_from_pattern.t - t.camera_from_pattern.translation()).norm() < 1e-3 &&
          c.marker_of == std::array<int, 3>{0, 1, 2}) {
        truth_listed = true;
        CHECK_FALSE(c.plausibility.upright);
        CHECK(c.plausibility.tilt_rad == Approx(M_PI / 3).margin(1e-3));
      }
    }
    CHECK(truth_listed);
    if (e.selected >= 0)
      CHECK(e.pose.camera_from_pattern.translation() != t.camera_from_pattern.translation());
    tin.gravity_cam.reset();  // without gravity, relative to the follower body: fine
    CHECK(est.estimate(tin).status == PoseStatus::Ok);
  }
}
