// What the follower's camera sees: a render::Scene from the two true poses, and the
// region of it the detector can read while tracking.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "tandem/follower/frame_pipeline.hpp"
#include "tandem/render/scene.hpp"
#include "tandem/sim/scenario.hpp"
#include "tandem/sim/vehicles.hpp"

namespace tandem::sim::detail {

struct ViewTruth {
  Eigen::Vector3d follower_in_pattern_m = Eigen::Vector3d::Zero();
  double relative_yaw_rad = 0;
};

// The scene at a capture (mid-exposure) with fixed clutter and per-frame noise seed.
render::Scene camera_scene(const Scenario& s, const follower::PipelineConfig& pc,
                           const Kinematics& leader, const Kinematics& follower,
                           const std::vector<render::ClutterObject>& clutter, uint64_t frame_seed);
ViewTruth view_truth(const render::Scene& scene);

// The pixel rectangle (x0, y0, x1, y1, inclusive) that holds every pixel the detector
// can read while tracking: the balls' silhouettes over the exposure and the tracking
// windows around the previous markers, both with margins; empty (x0 > x1) if a ball is
// out of view.
Eigen::Vector4i detector_region(const render::Scene& scene, const vision::Detection& previous,
                                const vision::DetectorConfig& dc);

}  // namespace tandem::sim::detail
