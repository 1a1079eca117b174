#include "tandem/pose/pose_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "tandem/pose/sphere_projection.hpp"

namespace tandem::pose {

namespace {

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = 0.5 * ((a.transpose() * b).trace() - 1.0);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

Eigen::Vector3d camera_centre(const P3PSolution& s) {
  return -(s.R.transpose() * s.t);
}

Eigen::Vector3d bearing(const Eigen::Vector2d& normalised) {
  return Eigen::Vector3d(normalised.x(), normalised.y(), 1.0).normalized();
}

P3PSolution as_solution(const Eigen::Isometry3d& camera_from_pattern) {
  P3PSolution s;
  s.R = camera_from_pattern.linear();
  s.t = camera_from_pattern.translation();
  return s;
}

bool undistort_markers(const camera::CameraModel& camera, const PoseInput& input,
                       std::array<Eigen::Vector2d, 3>& normalised) {
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& px = input.markers[i].centre_px;
    if (!px.allFinite() || !camera.undistort(camera.pixel_to_normalized(px), &normalised[i])) {
      return false;
    }
  }
  return true;
}

// Observation index at each rank of ascending image y.
std::array<int, 3> ranks_by_y(const PoseInput& input) {
  std::array<int, 3> by_y{0, 1, 2};
  std::sort(by_y.begin(), by_y.end(), [&](int a, int b) {
    return input.markers[a].centre_px.y() < input.markers[b].centre_px.y();
  });
  return by_y;
}

bool evaluated(const PoseEstimate& est, const std::array<int, 3>& marker_of) {
  for (int k = 0; k < est.candidate_count; ++k) {
    if (est.candidates[k].marker_of == marker_of) return true;
  }
  return false;
}

// The continuity gate around the previous pose, widened with its age.
struct Gate {
  double m, rad;
  bool within(const PoseCandidate& c) const {
    return c.continuity_m >= 0 && c.continuity_m <= m && c.continuity_rad <= rad;
  }
  double cost(const PoseCandidate& c) const { return c.continuity_m / m + c.continuity_rad / rad; }
};

// Indices of the distinct plausible poses among the considered candidates: candidates
// that are the same pose merge into the first.
int distinct_plausible(const PoseEstimate& est,
                       const std::function<bool(const PoseCandidate&)>& considered,
                       const PoseEstimatorConfig& config, std::array<int, 24>& rep) {
  int nrep = 0;
  for (int k = 0; k < est.candidate_count; ++k) {
    const PoseCandidate& c = est.candidates[k];
    if (!c.plausible() || !considered(c)) continue;
    bool merged = false;
    for (int r = 0; r < nrep && !merged; ++r) {
      const P3PSolution& o = est.candidates[rep[r]].camera_from_pattern;
      merged = (camera_centre(o) - camera_centre(c.camera_from_pattern)).norm() <=
                   config.same_pose_position_m &&
               rotation_angle(o.R, c.camera_from_pattern.R) <= config.same_pose_angle_rad;
    }
    if (!merged) rep[nrep++] = k;
  }
  return nrep;
}

// The best continuation wins if it is inside the gate and clearly better than the
// runner-up (or the only one inside).
void choose_by_continuity(const Gate& gate, double margin, const std::array<int, 24>& rep, int nrep,
                          PoseEstimate& est) {
  int best = rep[0], second = -1;
  for (int r = 1; r < nrep; ++r) {
    if (gate.cost(est.candidates[rep[r]]) < gate.cost(est.candidates[best])) {
      second = best, best = rep[r];
    } else if (second < 0 ||
               gate.cost(est.candidates[rep[r]]) < gate.cost(est.candidates[second])) {
      second = rep[r];
    }
  }
  est.selected = best;
  const PoseCandidate& b = est.candidates[best];
  const PoseCandidate& s = est.candidates[second];
  if (gate.within(b) && (!gate.within(s) || gate.cost(s) >= margin * gate.cost(b))) {
    est.status = PoseStatus::Ok;
  } else {
    est.status = PoseStatus::Ambiguous;
    est.reason = !gate.within(b) ? "several plausible poses, none continues the previous one"
                                 : "several plausible poses continue the previous one";
  }
}

// Without a previous pose: the most upright as the best guess, flagged ambiguous.
void choose_most_upright(const std::array<int, 24>& rep, int nrep, PoseEstimate& est) {
  int best = rep[0];
  for (int r = 1; r < nrep; ++r) {
    if (est.candidates[rep[r]].plausibility.tilt_rad < est.candidates[best].plausibility.tilt_rad) {
      best = rep[r];
    }
  }
  est.selected = best;
  est.status = PoseStatus::Ambiguous;
  est.reason = "several plausible poses and no previous pose";
}

// Without a previous pose to continue, a pose beyond the sort's range or from another
// correspondence is a guess.
void flag_guess(const PoseInput& input, PoseEstimate& est) {
  const PoseCandidate& c = est.candidates[est.selected];
  est.correspondence_fallback = !c.sorted_assignment;
  if (!(input.previous_camera_from_pattern && !est.continuity_break)) {
    est.status = PoseStatus::Ambiguous;
    est.reason = c.sorted_assignment
                     ? "correspondence uncertain: the middle ball may have left the middle"
                     : "only a correspondence other than the sort by y is plausible";
  }
}

// Overlapping blobs: their centres, and so the correspondence, are unreliable.
void flag_overlaps(const PoseInput& input, PoseEstimate& est) {
  for (int a = 0; a < 3 && est.status == PoseStatus::Ok; ++a) {
    for (int b = a + 1; b < 3; ++b) {
      const double ra = input.markers[a].radius_px, rb = input.markers[b].radius_px;
      if (ra > 0 && rb > 0 &&
          (input.markers[a].centre_px - input.markers[b].centre_px).norm() < ra + rb) {
        est.status = PoseStatus::Ambiguous;
        est.reason = "markers overlap";
      }
    }
  }
}

}  // namespace

struct PoseEstimator::Frame {
  const PoseInput& input;
  std::array<Eigen::Vector2d, 3> normalised;  // undistorted marker centres, by observation
  Eigen::Vector3d up_cam;                     // gravity's opposite, else the mount's up
  bool up_is_gravity;
};

std::string_view to_string(PoseStatus status) {
  switch (status) {
    case PoseStatus::Ok:
      return "ok";
    case PoseStatus::Ambiguous:
      return "ambiguous";
    case PoseStatus::NoSolution:
      return "no_solution";
  }
  return "?";
}

PoseEstimator::PoseEstimator(const camera::CameraModel& camera,
                             const geometry::MarkerPattern& pattern,
                             const geometry::CameraMount& mount, const PoseEstimatorConfig& config)
    : camera_(camera),
      pattern_(pattern),
      mount_(mount),
      config_(config),
      points_{pattern.left, pattern.middle, pattern.right},
      ia_pattern_(inscribed_angle_pattern(points_)) {
  // The nominal view: follower level, same heading, 1.5 m behind the leader.
  Eigen::Isometry3d leader_from_follower = Eigen::Isometry3d::Identity();
  leader_from_follower.translation() = Eigen::Vector3d(-1.5, 0, 0);
  const Eigen::Isometry3d camera_from_pattern = mount.body_from_camera.inverse() *
                                                leader_from_follower.inverse() *
                                                pattern.leader_from_pattern;
  std::array<double, 3> y{};
  for (int b = 0; b < 3; ++b) {
    const Eigen::Vector3d p = camera_from_pattern * points_[b];
    if (!(p.z() > 0)) {
      throw std::invalid_argument(
          "pose estimator: the camera does not see the pattern from behind the leader");
    }
    y[b] = p.y() / p.z();
  }
  ball_by_y_ = {0, 1, 2};
  std::sort(ball_by_y_.begin(), ball_by_y_.end(), [&](int a, int b) { return y[a] < y[b]; });
}

void PoseEstimator::evaluate(const Frame& frame, const Correspondence& corr,
                             PoseEstimate& est) const {
  P3PSolutions sols;
  const int n = solve(frame, corr, sols, est);
  for (int k = 0; k < n && est.candidate_count < static_cast<int>(est.candidates.size()); ++k) {
    PoseCandidate c;
    c.marker_of = corr.marker_of;
    c.sorted_assignment = corr.sorted;
    c.camera_from_pattern = sols[k];
    std::array<Eigen::Vector2d, 3> used;  // normalised coordinates of the ball centres
    for (int ball = 0; ball < 3; ++ball)
      used[ball] = frame.normalised[corr.marker_of[ball]];
    if (config_.correct_sphere_bias) correct_bias(frame, sols[k], used, c);
    check(frame, used, c);
    est.candidates[est.candidate_count++] = c;
  }
}

int PoseEstimator::solve(const Frame& frame, const Correspondence& corr, P3PSolutions& sols,
                         PoseEstimate& est) const {
  P3PBearings b;
  for (int ball = 0; ball < 3; ++ball)
    b[ball] = bearing(frame.normalised[corr.marker_of[ball]]);
  const PoseInput& input = frame.input;
  if (corr.track && config_.use_tracking && input.previous_camera_from_pattern) {
    const TrackingResult tr = track_inscribed_angle(
        b, ia_pattern_, as_solution(*input.previous_camera_from_pattern), sols);
    est.tracked = tr.tracked;
    return tr.count;
  }
  return solve_bearings(b, sols);
}

// The configured solver; the inscribed-angle one on the pattern constants computed once
// (the same solutions as solve_p3p, bit for bit).
int PoseEstimator::solve_bearings(const P3PBearings& bearings, P3PSolutions& sols) const {
  if (config_.solver == P3PSolver::InscribedAngle) {
    return solve_inscribed_angle(bearings, ia_pattern_, sols);
  }
  return solve_p3p(config_.solver, bearings, points_, sols);
}

// A ball's blob centre is not its centre's projection (sphere_projection.hpp): with this
// solution's ball positions, predict that offset through the lens, take it off the
// measurements and solve again; the continuation of this solution is the nearest one.
void PoseEstimator::correct_bias(const Frame& frame, const P3PSolution& sol,
                                 std::array<Eigen::Vector2d, 3>& used, PoseCandidate& c) const {
  bool corrected = true;
  for (int ball = 0; ball < 3 && corrected; ++ball) {
    const Eigen::Vector3d p = sol.R * points_[ball] + sol.t;
    Eigen::Vector2d projected;
    const Eigen::Vector2d blob =
        blob_centre_px(camera_, p, pattern_.ball_radius_m, config_.blob_centre);
    corrected = blob.allFinite() && camera_.project(p, &projected) &&
                camera_.undistort(
                    camera_.pixel_to_normalized(frame.input.markers[c.marker_of[ball]].centre_px -
                                                (blob - projected)),
                    &used[ball]);
  }
  if (!corrected) {
    for (int ball = 0; ball < 3; ++ball)
      used[ball] = frame.normalised[c.marker_of[ball]];
    return;
  }
  P3PBearings bc;
  for (int ball = 0; ball < 3; ++ball)
    bc[ball] = bearing(used[ball]);
  P3PSolutions again;
  const int m = solve_bearings(bc, again);
  double best = 1e300;
  for (int j = 0; j < m; ++j) {
    const double e = (again[j].t - sol.t).norm() + (again[j].R - sol.R).norm();
    if (e < best) best = e, c.camera_from_pattern = again[j];
  }
}

// Plausibility, re-projection onto the (corrected) measurements, apparent radii and
// continuity with the previous pose.
void PoseEstimator::check(const Frame& frame, const std::array<Eigen::Vector2d, 3>& used,
                          PoseCandidate& c) const {
  const PoseInput& input = frame.input;
  const P3PSolution& s = c.camera_from_pattern;
  c.plausibility = assess_plausibility(s, frame.up_cam, frame.up_is_gravity, config_.plausibility);
  c.reprojection_px = 0;
  c.radius_error_px = 0;
  const double fx = camera_.intrinsics().fx;
  bool projected = true;
  for (int ball = 0; ball < 3; ++ball) {
    const Eigen::Vector3d p = s.R * points_[ball] + s.t;
    Eigen::Vector2d px;
    if (!camera_.project(p, &px)) {
      projected = false;
      break;
    }
    const Eigen::Vector2d target = camera_.normalized_to_pixel(camera_.distort(used[ball]));
    c.reprojection_px = std::max(c.reprojection_px, (px - target).norm());
    const double measured = input.markers[c.marker_of[ball]].radius_px;
    if (measured > 0) {
      const double d = p.norm();
      const double predicted = fx * std::tan(std::asin(std::min(1.0, pattern_.ball_radius_m / d)));
      const double lo = predicted / config_.max_radius_ratio - config_.radius_slack_px;
      const double hi = predicted * config_.max_radius_ratio + config_.radius_slack_px;
      c.radius_error_px = std::max({c.radius_error_px, lo - measured, measured - hi});
    }
  }
  c.reprojects = projected && c.reprojection_px <= config_.max_reprojection_px;
  c.radius_ok = c.radius_error_px <= 0;
  if (input.previous_camera_from_pattern) {
    const P3PSolution prev = as_solution(*input.previous_camera_from_pattern);
    c.continuity_m = (camera_centre(s) - camera_centre(prev)).norm();
    c.continuity_rad = rotation_angle(s.R, prev.R);
  }
}

void PoseEstimator::select(const PoseInput& input, const Considered& considered,
                           PoseEstimate& est) const {
  est.selected = -1;
  est.reason = "";
  est.continuity_break = false;
  std::array<int, 24> rep{};
  const int nrep = distinct_plausible(est, considered, config_, rep);
  est.plausible_poses = nrep;
  if (nrep == 0) {
    est.status = PoseStatus::NoSolution;
    est.reason = est.candidate_count == 0 ? "P3P has no solution" : "no plausible solution";
    return;
  }
  const double age = std::max(0.0, input.previous_age_s);
  const Gate gate{config_.continuity_position_m + config_.max_relative_speed_m_s * age,
                  config_.continuity_angle_rad + config_.max_relative_rate_rad_s * age};
  if (nrep == 1) {
    est.status = PoseStatus::Ok;
    est.selected = rep[0];
  } else if (input.previous_camera_from_pattern) {
    choose_by_continuity(gate, config_.continuity_margin, rep, nrep, est);
  } else {
    choose_most_upright(rep, nrep, est);
  }
  if (input.previous_camera_from_pattern && est.selected >= 0) {
    est.continuity_break = !gate.within(est.candidates[est.selected]);
  }
}

bool PoseEstimator::sort_trusted(const PoseCandidate& c) const {
  const Eigen::Vector3d centre = camera_centre(c.camera_from_pattern);
  return c.sorted_assignment &&
         std::fabs(std::atan2(centre.y(), centre.x())) <= config_.max_sorted_azimuth_rad;
}

std::array<int, 3> PoseEstimator::marker_of_ranks(const std::array<int, 3>& rank_marker) const {
  std::array<int, 3> marker_of{};
  for (int rank = 0; rank < 3; ++rank)
    marker_of[ball_by_y_[rank]] = rank_marker[rank];
  return marker_of;
}

// The assignment whose markers lie nearest the previous pose's projected balls; false if
// a ball of the previous pose is not in view.
bool PoseEstimator::predicted_correspondence(const PoseInput& input,
                                             std::array<int, 3>& pick) const {
  std::array<Eigen::Vector2d, 3> predicted;
  for (int ball = 0; ball < 3; ++ball) {
    if (!camera_.project(*input.previous_camera_from_pattern * points_[ball], &predicted[ball]))
      return false;
  }
  double best = 1e300;
  std::array<int, 3> perm{0, 1, 2};
  pick = perm;
  do {
    double cost = 0;
    for (int ball = 0; ball < 3; ++ball) {
      cost += (input.markers[perm[ball]].centre_px - predicted[ball]).squaredNorm();
    }
    if (cost < best) best = cost, pick = perm;
  } while (std::next_permutation(perm.begin(), perm.end()));
  return true;
}

// Beyond the sort's range: the assignment that best matches the previous pose's
// projected balls, and the two orders in which the middle ball swapped with a neighbour;
// continuity decides between what is plausible. Nothing plausible: every order.
void PoseEstimator::choose_beyond_sort(const Frame& frame, const std::array<int, 3>& by_y,
                                       PoseEstimate& est) const {
  const PoseInput& input = frame.input;
  std::array<int, 3> pick{};
  if (input.previous_camera_from_pattern && predicted_correspondence(input, pick)) {
    est.predicted_assignment = true;
    if (!evaluated(est, pick)) evaluate(frame, {pick, false, true}, est);
  }
  for (int swap_with : {0, 2}) {
    std::array<int, 3> ranks = by_y;
    std::swap(ranks[1], ranks[swap_with]);
    const std::array<int, 3> alt = marker_of_ranks(ranks);
    if (!evaluated(est, alt)) evaluate(frame, {alt, false, false}, est);
  }
  auto any = [](const PoseCandidate&) { return true; };
  select(input, any, est);
  if (est.plausible_poses == 0) {
    std::array<int, 3> perm{0, 1, 2};
    do {
      if (!evaluated(est, perm)) evaluate(frame, {perm, false, false}, est);
    } while (std::next_permutation(perm.begin(), perm.end()));
    select(input, any, est);
  }
  if (est.selected >= 0) flag_guess(input, est);
}

PoseEstimate PoseEstimator::estimate(const PoseInput& input) const {
  PoseEstimate est;
  Frame frame{input, {}, {}, false};
  if (!undistort_markers(camera_, input, frame.normalised)) {
    est.reason = "a marker centre cannot be undistorted";
    return est;
  }
  frame.up_is_gravity = input.gravity_cam.has_value() && input.gravity_cam->norm() > 0;
  frame.up_cam = frame.up_is_gravity
                     ? Eigen::Vector3d(-input.gravity_cam->normalized())
                     : Eigen::Vector3d(mount_.body_from_camera.linear().transpose() *
                                       Eigen::Vector3d(0, 0, -1));
  // Correspondences: the paper's rule first, the markers sorted by image y take the
  // balls in their nominal y order. It is trusted when it gives a plausible pose within
  // max_sorted_azimuth of the leader's back (the middle ball stays between the outer
  // ones up to ~48 degrees for the paper's triangle); then it decides alone, also
  // against the previous pose (a continuity break is reported, not followed).
  const std::array<int, 3> by_y = ranks_by_y(input);
  evaluate(frame, {marker_of_ranks(by_y), true, true}, est);
  const auto trusted = [this](const PoseCandidate& c) { return sort_trusted(c); };
  bool any_trusted = false;
  for (int k = 0; k < est.candidate_count; ++k) {
    any_trusted = any_trusted || (est.candidates[k].plausible() && trusted(est.candidates[k]));
  }
  if (any_trusted) {
    select(input, trusted, est);
  } else {
    choose_beyond_sort(frame, by_y, est);
  }
  flag_overlaps(input, est);
  if (est.selected >= 0) {
    const P3PSolution& s = est.candidates[est.selected].camera_from_pattern;
    Eigen::Isometry3d camera_from_pattern = Eigen::Isometry3d::Identity();
    camera_from_pattern.linear() = s.R;
    camera_from_pattern.translation() = s.t;
    est.pose = relative_pose(camera_from_pattern, pattern_, mount_);
  }
  return est;
}

}  // namespace tandem::pose
