// The one detect -> pose step of the follower (docs/follower.md, pipeline): a frame goes
// through the ball detector (tracking the previous frame's markers when it had three),
// then, with three markers, through the PoseEstimator fed the previous good pose for
// continuity; the outcome is one FrameStatus merging both. Used by `tandem pose`, the
// pose-accuracy tests and the Follower. Pure: no I/O, no clocks (capture time is passed
// in); everything is allocated by the constructor, process() does not touch the heap.
#pragma once

#include <stdint.h>

#include <Eigen/Geometry>
#include <optional>

#include "tandem/camera/camera_model.hpp"
#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/pose/pose_estimator.hpp"
#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/detection.hpp"
#include "tandem/vision/detector.hpp"
#include "tandem/vision/pixel_format.hpp"

namespace tandem::follower {

enum class FrameStatus : uint8_t {
  Ok,                // a pose, the one physical solution
  NoMarkers,         // the detector found no round region
  TooFewMarkers,     // fewer than three that can form the pattern
  AmbiguousMarkers,  // another round region could stand in for a ball
  NoPose,            // three markers, but no plausible pose
  AmbiguousPose,     // several plausible poses, none clearly continuing the last one
  InvalidFrame,      // wrong size, stride or null data
};
const char* to_string(FrameStatus s);

// Which blob centre goes to P3P (the estimator models the ball-centre bias for it).
enum class CentreKind : uint8_t { Subpixel, BoundingBox };

struct PipelineConfig {
  camera::CameraModel camera = camera::CameraModel::reference();  // its size is the frame size
  geometry::MarkerPattern pattern = geometry::MarkerPattern::paper();
  geometry::CameraMount mount = geometry::CameraMount::paper_vertical();
  vision::ColorLut lut = vision::ColorLut::from_model(vision::ColorModel{});
  vision::DetectorConfig detector;
  pose::PoseEstimatorConfig pose;  // pose.blob_centre is set from `centre`
  CentreKind centre = CentreKind::Subpixel;
  bool track = true;            // detector tracking after a frame with three markers
  bool use_history = true;      // feed the previous good pose for continuity
  double max_history_ms = 100;  // an older previous pose is not used
  // Give the estimator gravity from the follower's attitude (NavState roll/pitch) for
  // its plausibility test (the pattern within 45 deg of upright); without it, or with no
  // NavState within max_imu_age_ms of the capture, the camera's mount defines "up" (65 deg,
  // which must allow for the follower's own tilt).
  bool use_imu_gravity = true;
  double max_imu_age_ms = 100;
};

struct FramePipelineResult {
  FrameStatus status = FrameStatus::NoMarkers;
  uint64_t capture_us = 0;
  vision::Detection detection;
  bool pose_ran = false;        // three markers went to the estimator
  bool had_history = false;     // it was given the previous pose
  pose::PoseEstimate estimate;  // valid when pose_ran
  // Valid when status == Ok (copies of estimate.pose):
  Eigen::Vector3d follower_in_pattern_m = Eigen::Vector3d::Zero();
  double relative_yaw_rad = 0;
  double bearing_rad = 0;  // azimuth of the pattern centre in the follower body, right +
};

class FramePipeline {
 public:
  // Throws std::invalid_argument on a frame size that is not even or a camera that does
  // not see the pattern from the nominal position (the estimator's check).
  explicit FramePipeline(const PipelineConfig& config);

  // detect() then solve().
  const FramePipelineResult& process(const vision::ImageView& frame, uint64_t capture_us,
                                     const std::optional<Eigen::Vector3d>& gravity_cam = {});
  // The two steps, for callers that time them or share one detection between pipelines.
  const vision::Detection& detect(const vision::ImageView& frame);
  const FramePipelineResult& solve(const vision::Detection& detection, uint64_t capture_us,
                                   const std::optional<Eigen::Vector3d>& gravity_cam = {});
  // Forget the tracked markers and the previous pose (unrelated frames follow).
  void reset();

  const FramePipelineResult& result() const { return result_; }
  const PipelineConfig& config() const { return config_; }
  const pose::PoseEstimator& estimator() const { return estimator_; }

 private:
  pose::PoseInput pose_input(const vision::Detection& d, uint64_t capture_us,
                             const std::optional<Eigen::Vector3d>& gravity_cam) const;
  void merge_status();
  void update_history();

  PipelineConfig config_;
  pose::PoseEstimator estimator_;
  vision::Detector detector_;
  vision::Detection previous_detection_;
  bool has_previous_pose_ = false;
  Eigen::Isometry3d previous_pose_ = Eigen::Isometry3d::Identity();
  uint64_t previous_pose_us_ = 0;
  FramePipelineResult result_;
};

// The bearing (rad, right positive) of the pattern origin seen from the follower body.
double pattern_bearing_rad(const pose::RelativePose& pose);

}  // namespace tandem::follower
