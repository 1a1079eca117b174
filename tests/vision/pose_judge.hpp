// What the follower would act on in a scenario-grid frame: the detector's three markers
// through the follower's own pose step (FramePipeline::solve: P3P, then the plausibility
// test of docs/pose.md: in range, pattern upright, seen from behind). A detector false
// positive only matters to the follower when it comes out as an ok pose, so the grid
// reports both. Two variants of "up", as the follower can run: gravity from the
// follower's IMU (follower.yaml's default, use_imu_gravity: true; here the scene's exact
// gravity: a perfect IMU) and the camera mount's up (without it, or with a stale NavState).
#pragma once

#include <Eigen/Core>

#include "tandem/follower/frame_pipeline.hpp"
#include "tandem/render/scene.hpp"
#include "tandem/vision/detection.hpp"

namespace tandem::vision_scoring {

struct PoseVerdict {
  bool ok_mount_up = false;  // an ok pose with the mount's up (no IMU gravity)
  bool ok_gravity = false;   // an ok pose with the IMU's gravity (the default)
};

class PoseJudge {
 public:
  PoseJudge() : pipeline_(config()) {}

  // Each frame alone: config() turns tracking and the pose history off.
  PoseVerdict judge(const vision::Detection& d, const render::Scene& scene) {
    PoseVerdict v;
    v.ok_mount_up = pipeline_.solve(d, 0).status == follower::FrameStatus::Ok;
    v.ok_gravity =
        pipeline_.solve(d, 0, render::down_in_camera(scene)).status == follower::FrameStatus::Ok;
    return v;
  }

 private:
  static follower::PipelineConfig config() {
    follower::PipelineConfig c;
    c.track = false;
    c.use_history = false;
    return c;
  }
  follower::FramePipeline pipeline_;
};

}  // namespace tandem::vision_scoring
