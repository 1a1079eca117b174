// From three detected ball centres to the follower's pose relative to the leader's
// pattern (docs/pose.md §5-6): undistort, optional sphere-centre bias correction, the
// correspondences by image y (the paper's rule; the camera is rolled 90 degrees so the
// horizontal pattern spreads along y), P3P, then the one physical solution chosen by
// operating-range constraints and temporal continuity. Frames where no unique choice is
// possible are flagged ambiguous, never silently guessed. Pure: no I/O.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <optional>
#include <string_view>

#include "tandem/camera/camera_model.hpp"
#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/pose/inscribed_angle_p3p.hpp"
#include "tandem/pose/p3p.hpp"
#include "tandem/pose/plausibility.hpp"
#include "tandem/pose/relative_pose.hpp"
#include "tandem/pose/sphere_projection.hpp"

namespace tandem::pose {

struct MarkerObservation {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // image centre of the blob (distorted)
  double radius_px = 0;                                 // apparent radius; <= 0: unknown
};

enum class PoseStatus { Ok, Ambiguous, NoSolution };
std::string_view to_string(PoseStatus status);

struct PoseEstimatorConfig {
  P3PSolver solver = P3PSolver::InscribedAngle;
  PlausibilityConfig plausibility;
  // Take the offset of a ball's blob centre from its centre's projection off the
  // measurements, modelled through the lens for the detector's kind of centre.
  bool correct_sphere_bias = true;
  BlobCentre blob_centre = BlobCentre::BoundingBox;
  // Re-projected ball centres must land within this of the (corrected) measurements:
  // exact for P3P, so this catches numerical failures and lens-edge undistortion.
  double max_reprojection_px = 0.5;
  // Measured ball radius against f * tan(asin(r / d)): within a factor, plus slack
  // (a bounding box quantised to 2 px gives about +-1 px).
  double max_radius_ratio = 1.35;
  double radius_slack_px = 1.0;
  // Temporal continuity: a candidate continues the previous pose if the camera moved by
  // less than floor + speed * age and turned by less than floor + rate * age, age being
  // PoseInput::previous_age_s. The floors cover the estimate's own jitter (at 5 m and
  // 0.5 px: p99 ~0.2 m, p99.9 ~13 degrees); the other candidates are typically > 1 m or
  // > 20 degrees away.
  double continuity_position_m = 0.3;
  double continuity_angle_rad = 15.0 * M_PI / 180;
  double max_relative_speed_m_s = 3.0;
  double max_relative_rate_rad_s = 2.0;
  // Several candidates inside the gate: the best must cost (distance / gate, summed over
  // position and angle) at most 1 / margin of the runner-up's.
  double continuity_margin = 2.0;
  // Plausible candidates closer than this are one pose (near-double roots, noise).
  double same_pose_position_m = 0.01;
  double same_pose_angle_rad = 2.0 * M_PI / 180;
  // The sort by image y decides alone when it gives a plausible pose seen within this
  // azimuth from the leader's back (measured: 1 wrong correspondence in 18 726 poses at
  // 25-30 degrees, none below); beyond it the prediction from the previous pose and the
  // neighbouring orders compete by continuity.
  double max_sorted_azimuth_rad = 30.0 * M_PI / 180;
  // With a previous pose: track its root (P3P Newton continuation) instead of the full
  // search. Faster, but the other candidates are not computed, so ambiguity cannot be
  // detected while tracking succeeds.
  bool use_tracking = false;
};

struct PoseInput {
  std::array<MarkerObservation, 3> markers;
  std::optional<Eigen::Vector3d> gravity_cam;  // unit, down, camera frame (follower IMU)
  std::optional<Eigen::Isometry3d> previous_camera_from_pattern;  // last (or predicted) pose
  double previous_age_s = 1.0 / 60;  // how old that pose is (s); widens the continuity gate
};

// One P3P solution under one correspondence, with every check's outcome.
struct PoseCandidate {
  P3PSolution camera_from_pattern;
  std::array<int, 3> marker_of{};  // observation index used as left, middle, right ball
  bool sorted_assignment = true;   // the correspondence of the sort by image y
  Plausibility plausibility;
  double reprojection_px = 0;  // worst of the three balls
  double radius_error_px = 0;  // worst |measured - predicted| beyond the ratio; 0 if unknown
  bool reprojects = false, radius_ok = false;
  double continuity_m = -1, continuity_rad = -1;  // against the previous pose; -1 without
  bool plausible() const { return plausibility.ok() && reprojects && radius_ok; }
};

struct PoseEstimate {
  PoseStatus status = PoseStatus::NoSolution;
  // Index into candidates of the chosen pose: set when ok, and when ambiguous as the
  // best guess (closest to the previous pose, else most upright) for diagnostics only.
  int selected = -1;
  int plausible_poses = 0;               // distinct plausible poses (after merging)
  bool predicted_assignment = false;     // correspondences from the previous pose, not the sort
  bool correspondence_fallback = false;  // the chosen pose uses another correspondence
  bool tracked = false;                  // the P3P tracking path produced the pose
  bool continuity_break = false;         // the selected pose is outside the continuity gate
  const char* reason = "";               // why no solution / why ambiguous
  RelativePose pose;                     // of candidates[selected]; valid when selected >= 0
  int candidate_count = 0;
  std::array<PoseCandidate, 24> candidates;  // six correspondences x four solutions
};

class PoseEstimator {
 public:
  // Throws std::invalid_argument if the camera does not see the pattern from the
  // nominal follower position (1.5 m behind the leader), where the y order is fixed.
  PoseEstimator(const camera::CameraModel& camera, const geometry::MarkerPattern& pattern,
                const geometry::CameraMount& mount, const PoseEstimatorConfig& config = {});

  PoseEstimate estimate(const PoseInput& input) const;

  // Pattern ball (0 left, 1 middle, 2 right) expected at the smallest, middle and
  // largest image y.
  const std::array<int, 3>& ball_by_ascending_y() const { return ball_by_y_; }
  const PoseEstimatorConfig& config() const { return config_; }

 private:
  struct Frame;  // what every correspondence of one frame shares (pose_estimator.cpp)
  // One correspondence to solve: the observation used as left, middle, right ball.
  struct Correspondence {
    std::array<int, 3> marker_of{};
    bool sorted = false;  // the sort by image y
    bool track = false;   // may continue the previous pose's root (use_tracking)
  };
  using Considered = std::function<bool(const PoseCandidate&)>;

  // Steps of estimate().
  bool sort_trusted(const PoseCandidate& c) const;
  std::array<int, 3> marker_of_ranks(const std::array<int, 3>& rank_marker) const;
  bool predicted_correspondence(const PoseInput& input, std::array<int, 3>& pick) const;
  void choose_beyond_sort(const Frame& frame, const std::array<int, 3>& by_y,
                          PoseEstimate& est) const;
  void select(const PoseInput& input, const Considered& considered, PoseEstimate& est) const;
  // Steps of evaluate(): one correspondence's P3P solutions become candidates.
  void evaluate(const Frame& frame, const Correspondence& corr, PoseEstimate& est) const;
  int solve(const Frame& frame, const Correspondence& corr, P3PSolutions& sols,
            PoseEstimate& est) const;
  int solve_bearings(const P3PBearings& bearings, P3PSolutions& sols) const;
  void correct_bias(const Frame& frame, const P3PSolution& sol,
                    std::array<Eigen::Vector2d, 3>& used, PoseCandidate& c) const;
  void check(const Frame& frame, const std::array<Eigen::Vector2d, 3>& used,
             PoseCandidate& c) const;

  camera::CameraModel camera_;
  geometry::MarkerPattern pattern_;
  geometry::CameraMount mount_;
  PoseEstimatorConfig config_;
  P3PPoints points_;
  InscribedAnglePattern ia_pattern_;  // points_' constants for the inscribed-angle solver, once
  std::array<int, 3> ball_by_y_{};
};

}  // namespace tandem::pose
