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

}  // namespace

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
      points_{pattern.left, pattern.middle, pattern.right} {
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

void PoseEstimator::evaluate(const std::array<Eigen::Vector2d, 3>& normalised,
                             const PoseInput& input, const std::array<int, 3>& marker_of,
                             bool sorted, bool track, const Eigen::Vector3d& up_cam,
                             bool up_is_gravity, PoseEstimate& est) const {
  P3PBearings b;
  for (int ball = 0; ball < 3; ++ball)
    b[ball] = bearing(normalised[marker_of[ball]]);
  P3PSolutions sols;
  int n = 0;
  if (track && config_.use_tracking && input.previous_camera_from_pattern) {
    P3PSolution prev;
    prev.R = input.previous_camera_from_pattern->linear();
    prev.t = input.previous_camera_from_pattern->translation();
    const TrackingResult tr = solve_p3p_tracking(b, points_, prev, sols);
    n = tr.count;
    est.tracked = tr.tracked;
  } else {
    n = solve_p3p(config_.solver, b, points_, sols);
  }
  const double fx = camera_.intrinsics().fx;
  for (int k = 0; k < n && est.candidate_count < static_cast<int>(est.candidates.size()); ++k) {
    PoseCandidate c;
    c.marker_of = marker_of;
    c.sorted_assignment = sorted;
    c.camera_from_pattern = sols[k];
    // A ball's blob centre is not its centre's projection (sphere_projection.hpp): with
    // this solution's ball positions, predict that offset through the lens, take it off
    // the measurements and solve again; the continuation of this solution is the
    // nearest one.
    std::array<Eigen::Vector2d, 3> used;  // normalised coordinates of the ball centres
    for (int ball = 0; ball < 3; ++ball)
      used[ball] = normalised[marker_of[ball]];
    if (config_.correct_sphere_bias) {
      bool corrected = true;
      for (int ball = 0; ball < 3 && corrected; ++ball) {
        const Eigen::Vector3d p = sols[k].R * points_[ball] + sols[k].t;
        Eigen::Vector2d projected;
        const Eigen::Vector2d blob =
            blob_centre_px(camera_, p, pattern_.ball_radius_m, config_.blob_centre);
        corrected =
            blob.allFinite() && camera_.project(p, &projected) &&
            camera_.undistort(camera_.pixel_to_normalized(input.markers[marker_of[ball]].centre_px -
                                                          (blob - projected)),
                              &used[ball]);
      }
      if (corrected) {
        P3PBearings bc;
        for (int ball = 0; ball < 3; ++ball)
          bc[ball] = bearing(used[ball]);
        P3PSolutions again;
        const int m = solve_p3p(config_.solver, bc, points_, again);
        double best = 1e300;
        for (int j = 0; j < m; ++j) {
          const double e = (again[j].t - sols[k].t).norm() + (again[j].R - sols[k].R).norm();
          if (e < best) best = e, c.camera_from_pattern = again[j];
        }
      } else {
        for (int ball = 0; ball < 3; ++ball)
          used[ball] = normalised[marker_of[ball]];
      }
    }
    const P3PSolution& s = c.camera_from_pattern;
    c.plausibility = assess_plausibility(s, up_cam, up_is_gravity, config_.plausibility);
    c.reprojection_px = 0;
    c.radius_error_px = 0;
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
      const double measured = input.markers[marker_of[ball]].radius_px;
      if (measured > 0) {
        const double d = p.norm();
        const double predicted =
            fx * std::tan(std::asin(std::min(1.0, pattern_.ball_radius_m / d)));
        const double lo = predicted / config_.max_radius_ratio - config_.radius_slack_px;
        const double hi = predicted * config_.max_radius_ratio + config_.radius_slack_px;
        c.radius_error_px = std::max({c.radius_error_px, lo - measured, measured - hi});
      }
    }
    c.reprojects = projected && c.reprojection_px <= config_.max_reprojection_px;
    c.radius_ok = c.radius_error_px <= 0;
    if (input.previous_camera_from_pattern) {
      P3PSolution prev;
      prev.R = input.previous_camera_from_pattern->linear();
      prev.t = input.previous_camera_from_pattern->translation();
      c.continuity_m = (camera_centre(s) - camera_centre(prev)).norm();
      c.continuity_rad = rotation_angle(s.R, prev.R);
    }
    est.candidates[est.candidate_count++] = c;
  }
}

void PoseEstimator::select(const PoseInput& input,
                           const std::function<bool(const PoseCandidate&)>& considered,
                           PoseEstimate& est) const {
  est.selected = -1;
  est.reason = "";
  est.continuity_break = false;
  // Distinct plausible poses: merge candidates that are the same pose.
  std::array<int, 24> rep{};
  int nrep = 0;
  for (int k = 0; k < est.candidate_count; ++k) {
    const PoseCandidate& c = est.candidates[k];
    if (!c.plausible() || !considered(c)) continue;
    bool merged = false;
    for (int r = 0; r < nrep && !merged; ++r) {
      const P3PSolution& o = est.candidates[rep[r]].camera_from_pattern;
      merged = (camera_centre(o) - camera_centre(c.camera_from_pattern)).norm() <=
                   config_.same_pose_position_m &&
               rotation_angle(o.R, c.camera_from_pattern.R) <= config_.same_pose_angle_rad;
    }
    if (!merged) rep[nrep++] = k;
  }
  est.plausible_poses = nrep;
  if (nrep == 0) {
    est.status = PoseStatus::NoSolution;
    est.reason = est.candidate_count == 0 ? "P3P has no solution" : "no plausible solution";
    return;
  }
  const double age = std::max(0.0, input.previous_age_s);
  const double gate_m = config_.continuity_position_m + config_.max_relative_speed_m_s * age;
  const double gate_rad = config_.continuity_angle_rad + config_.max_relative_rate_rad_s * age;
  auto within_gate = [&](const PoseCandidate& c) {
    return c.continuity_m >= 0 && c.continuity_m <= gate_m && c.continuity_rad <= gate_rad;
  };
  auto cost = [&](const PoseCandidate& c) {
    return c.continuity_m / gate_m + c.continuity_rad / gate_rad;
  };
  if (nrep == 1) {
    est.status = PoseStatus::Ok;
    est.selected = rep[0];
  } else if (input.previous_camera_from_pattern) {
    // The best continuation wins if it is inside the gate and clearly better than the
    // runner-up (or the only one inside).
    int best = rep[0], second = -1;
    for (int r = 1; r < nrep; ++r) {
      if (cost(est.candidates[rep[r]]) < cost(est.candidates[best])) {
        second = best, best = rep[r];
      } else if (second < 0 || cost(est.candidates[rep[r]]) < cost(est.candidates[second])) {
        second = rep[r];
      }
    }
    est.selected = best;
    const PoseCandidate& b = est.candidates[best];
    const PoseCandidate& s = est.candidates[second];
    if (within_gate(b) && (!within_gate(s) || cost(s) >= config_.continuity_margin * cost(b))) {
      est.status = PoseStatus::Ok;
    } else {
      est.status = PoseStatus::Ambiguous;
      est.reason = !within_gate(b) ? "several plausible poses, none continues the previous one"
                                   : "several plausible poses continue the previous one";
    }
  } else {
    int best = rep[0];
    for (int r = 1; r < nrep; ++r) {
      if (est.candidates[rep[r]].plausibility.tilt_rad <
          est.candidates[best].plausibility.tilt_rad) {
        best = rep[r];
      }
    }
    est.selected = best;
    est.status = PoseStatus::Ambiguous;
    est.reason = "several plausible poses and no previous pose";
  }
  if (input.previous_camera_from_pattern && est.selected >= 0) {
    est.continuity_break = !within_gate(est.candidates[est.selected]);
  }
}

PoseEstimate PoseEstimator::estimate(const PoseInput& input) const {
  PoseEstimate est;
  std::array<Eigen::Vector2d, 3> normalised;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& px = input.markers[i].centre_px;
    if (!px.allFinite() || !camera_.undistort(camera_.pixel_to_normalized(px), &normalised[i])) {
      est.reason = "a marker centre cannot be undistorted";
      return est;
    }
  }
  const bool up_is_gravity = input.gravity_cam.has_value() && input.gravity_cam->norm() > 0;
  const Eigen::Vector3d up_cam =
      up_is_gravity ? Eigen::Vector3d(-input.gravity_cam->normalized())
                    : Eigen::Vector3d(mount_.body_from_camera.linear().transpose() *
                                      Eigen::Vector3d(0, 0, -1));
  // Correspondences: the paper's rule first, the markers sorted by image y take the
  // balls in their nominal y order. It is trusted when it gives a plausible pose within
  // max_sorted_azimuth of the leader's back (the middle ball stays between the outer
  // ones up to ~48 degrees for the paper's triangle); then it decides alone, also
  // against the previous pose (a continuity break is reported, not followed).
  std::array<int, 3> by_y{0, 1, 2};  // rank -> marker
  std::sort(by_y.begin(), by_y.end(), [&](int a, int b) {
    return input.markers[a].centre_px.y() < input.markers[b].centre_px.y();
  });
  auto from_ranks = [&](const std::array<int, 3>& rank_marker) {
    std::array<int, 3> marker_of{};
    for (int rank = 0; rank < 3; ++rank)
      marker_of[ball_by_y_[rank]] = rank_marker[rank];
    return marker_of;
  };
  auto evaluated = [&](const std::array<int, 3>& marker_of) {
    for (int k = 0; k < est.candidate_count; ++k) {
      if (est.candidates[k].marker_of == marker_of) return true;
    }
    return false;
  };
  const std::array<int, 3> sorted_marker_of = from_ranks(by_y);
  evaluate(normalised, input, sorted_marker_of, true, true, up_cam, up_is_gravity, est);
  auto azimuth = [&](const PoseCandidate& c) {
    const Eigen::Vector3d centre = camera_centre(c.camera_from_pattern);
    return std::fabs(std::atan2(centre.y(), centre.x()));
  };
  auto trusted = [&](const PoseCandidate& c) {
    return c.sorted_assignment && azimuth(c) <= config_.max_sorted_azimuth_rad;
  };
  bool sort_trusted = false;
  for (int k = 0; k < est.candidate_count; ++k) {
    sort_trusted = sort_trusted || (est.candidates[k].plausible() && trusted(est.candidates[k]));
  }
  if (sort_trusted) {
    select(input, trusted, est);
  } else {
    // Beyond the sort's range: the assignment that best matches the previous pose's
    // projected balls, and the two orders in which the middle ball swapped with a
    // neighbour; continuity decides between what is plausible.
    if (input.previous_camera_from_pattern) {
      std::array<Eigen::Vector2d, 3> predicted;
      bool visible = true;
      for (int ball = 0; ball < 3 && visible; ++ball) {
        visible =
            camera_.project(*input.previous_camera_from_pattern * points_[ball], &predicted[ball]);
      }
      if (visible) {
        double best = 1e300;
        std::array<int, 3> perm{0, 1, 2}, pick = perm;
        do {
          double cost = 0;
          for (int ball = 0; ball < 3; ++ball) {
            cost += (input.markers[perm[ball]].centre_px - predicted[ball]).squaredNorm();
          }
          if (cost < best) best = cost, pick = perm;
        } while (std::next_permutation(perm.begin(), perm.end()));
        est.predicted_assignment = true;
        if (!evaluated(pick))
          evaluate(normalised, input, pick, false, true, up_cam, up_is_gravity, est);
      }
    }
    for (int swap_with : {0, 2}) {
      std::array<int, 3> ranks = by_y;
      std::swap(ranks[1], ranks[swap_with]);
      const std::array<int, 3> alt = from_ranks(ranks);
      if (!evaluated(alt))
        evaluate(normalised, input, alt, false, false, up_cam, up_is_gravity, est);
    }
    auto any = [](const PoseCandidate&) { return true; };
    select(input, any, est);
    if (est.plausible_poses == 0) {
      std::array<int, 3> perm{0, 1, 2};
      do {
        if (!evaluated(perm))
          evaluate(normalised, input, perm, false, false, up_cam, up_is_gravity, est);
      } while (std::next_permutation(perm.begin(), perm.end()));
      select(input, any, est);
    }
    if (est.selected >= 0) {
      const PoseCandidate& c = est.candidates[est.selected];
      est.correspondence_fallback = !c.sorted_assignment;
      // Without a previous pose to continue, a pose beyond the sort's range or from
      // another correspondence is a guess.
      if (!(input.previous_camera_from_pattern && !est.continuity_break)) {
        est.status = PoseStatus::Ambiguous;
        est.reason = c.sorted_assignment
                         ? "correspondence uncertain: the middle ball may have left the middle"
                         : "only a correspondence other than the sort by y is plausible";
      }
    }
  }
  // Overlapping blobs: their centres, and so the correspondence, are unreliable.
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
