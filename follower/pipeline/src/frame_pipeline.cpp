#include "tandem/follower/frame_pipeline.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tandem/follower/detector_config.hpp"

namespace tandem::follower {

namespace {

// The estimator is told which kind of blob centre it gets (it models its bias), the
// detector the camera's focal length and the marker's triangle (detector_config.hpp).
PipelineConfig normalised(PipelineConfig c) {
  c.pose.blob_centre =
      c.centre == CentreKind::Subpixel ? pose::BlobCentre::Centroid : pose::BlobCentre::BoundingBox;
  const camera::Intrinsics& k = c.camera.intrinsics();
  c.detector = detector_config_for(c.camera, c.pattern, c.detector);
  if (k.width <= 0 || k.height <= 0 || (k.width & 1) || (k.height & 1)) {
    throw std::invalid_argument("image size " + std::to_string(k.width) + "x" +
                                std::to_string(k.height) + " must be even (Bayer cells)");
  }
  return c;
}

}  // namespace

const char* to_string(FrameStatus s) {
  switch (s) {
    case FrameStatus::Ok:
      return "Ok";
    case FrameStatus::NoMarkers:
      return "NoMarkers";
    case FrameStatus::TooFewMarkers:
      return "TooFewMarkers";
    case FrameStatus::AmbiguousMarkers:
      return "AmbiguousMarkers";
    case FrameStatus::NoPose:
      return "NoPose";
    case FrameStatus::AmbiguousPose:
      return "AmbiguousPose";
    case FrameStatus::InvalidFrame:
      return "InvalidFrame";
  }
  return "?";
}

double pattern_bearing_rad(const pose::RelativePose& p) {
  const Eigen::Vector3d origin_in_body =
      p.pattern_from_follower.inverse() * Eigen::Vector3d::Zero();
  return std::atan2(origin_in_body.y(), origin_in_body.x());
}

FramePipeline::FramePipeline(const PipelineConfig& config)
    : config_(normalised(config)),
      estimator_(config_.camera, config_.pattern, config_.mount, config_.pose),
      detector_(config_.camera.intrinsics().width, config_.camera.intrinsics().height, config_.lut,
                config_.detector) {}

void FramePipeline::reset() {
  previous_detection_ = vision::Detection{};
  has_previous_pose_ = false;
}

const FramePipelineResult& FramePipeline::process(
    const vision::ImageView& frame, uint64_t capture_us,
    const std::optional<Eigen::Vector3d>& gravity_cam) {
  return solve(detect(frame), capture_us, gravity_cam);
}

// Tracking searches near the previous markers first and falls back on the full scan.
const vision::Detection& FramePipeline::detect(const vision::ImageView& frame) {
  const vision::Detection& d =
      config_.track ? detector_.track(frame, previous_detection_) : detector_.detect(frame);
  previous_detection_ = d;
  return d;
}

pose::PoseInput FramePipeline::pose_input(const vision::Detection& d, uint64_t capture_us,
                                          const std::optional<Eigen::Vector3d>& gravity_cam) const {
  pose::PoseInput in;
  const bool bbox = config_.centre == CentreKind::BoundingBox;
  for (size_t i = 0; i < 3; ++i) {
    const vision::Marker& m = d.markers[i];
    in.markers[i].centre_px =
        bbox ? Eigen::Vector2d(m.bbox_x_px, m.bbox_y_px) : Eigen::Vector2d(m.x_px, m.y_px);
    in.markers[i].radius_px = m.radius_px;
  }
  in.gravity_cam = gravity_cam;
  if (result_.had_history) {
    in.previous_camera_from_pattern = previous_pose_;
    in.previous_age_s = double(capture_us - previous_pose_us_) * 1e-6;
  }
  return in;
}

const FramePipelineResult& FramePipeline::solve(const vision::Detection& detection,
                                                uint64_t capture_us,
                                                const std::optional<Eigen::Vector3d>& gravity_cam) {
  FramePipelineResult& r = result_;
  if (&detection != &r.detection) r.detection = detection;
  r.capture_us = capture_us;
  // Three markers (detector ok, ambiguous or an inconsistent triple): the estimator runs.
  r.pose_ran =
      r.detection.count == 3 && r.detection.status != vision::DetectionStatus::InvalidFrame;
  r.had_history = config_.use_history && has_previous_pose_ && capture_us > previous_pose_us_ &&
                  double(capture_us - previous_pose_us_) <= config_.max_history_ms * 1e3;
  if (r.pose_ran) {
    r.estimate = estimator_.estimate(pose_input(r.detection, capture_us, gravity_cam));
  } else {
    r.estimate.status = pose::PoseStatus::NoSolution;
    r.estimate.selected = -1;
    r.estimate.candidate_count = 0;
    r.estimate.plausible_poses = 0;
    r.estimate.reason = "";
  }
  merge_status();
  update_history();
  return r;
}

// The detector's status when it found no three markers; a detection in doubt makes any
// pose ambiguous; else the estimator's.
void FramePipeline::merge_status() {
  FramePipelineResult& r = result_;
  if (r.detection.status == vision::DetectionStatus::InvalidFrame) {
    r.status = FrameStatus::InvalidFrame;
  } else if (!r.pose_ran) {
    r.status = r.detection.count == 0 ? FrameStatus::NoMarkers : FrameStatus::TooFewMarkers;
  } else if (r.detection.status == vision::DetectionStatus::Ambiguous) {
    r.status = FrameStatus::AmbiguousMarkers;
  } else if (r.estimate.status == pose::PoseStatus::Ok) {
    r.status = FrameStatus::Ok;
  } else if (r.estimate.status == pose::PoseStatus::Ambiguous) {
    r.status = FrameStatus::AmbiguousPose;
  } else {
    r.status = FrameStatus::NoPose;
  }
}

// Continuity only from an ok pose of the previous frame: anything else forgets it.
void FramePipeline::update_history() {
  FramePipelineResult& r = result_;
  has_previous_pose_ = r.status == FrameStatus::Ok;
  if (r.status != FrameStatus::Ok) return;
  previous_pose_ = r.estimate.pose.camera_from_pattern;
  previous_pose_us_ = r.capture_us;
  r.follower_in_pattern_m = r.estimate.pose.follower_in_pattern_m;
  r.relative_yaw_rad = r.estimate.pose.relative_yaw_rad;
  r.bearing_rad = pattern_bearing_rad(r.estimate.pose);
}

}  // namespace tandem::follower
