#include <cmath>

#include "tandem/geometry/marker_pattern.hpp"
#include "tandem/render/ground_truth.hpp"

namespace tandem::render {

namespace {
nlohmann::json v2(const Eigen::Vector2d& v) {
  return {v.x(), v.y()};
}
nlohmann::json v3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace

nlohmann::json to_json(const GroundTruth& t) {
  using nlohmann::json;
  json balls = json::array();
  for (const auto& b : t.balls) {
    balls.push_back({{"name", b.name},
                     {"visible", b.visible},
                     {"in_image", b.in_image},
                     {"unoccluded_fraction", b.unoccluded_fraction},
                     {"centre_camera_m", v3(b.centre_camera_m)},
                     {"distance_m", b.distance_m},
                     {"centre_px", v2(b.centre_px)},
                     {"ellipse_centre_px", v2(b.ellipse_centre_px)},
                     {"silhouette_centroid_px", v2(b.silhouette_centroid_px)},
                     {"exposure_centroid_px", v2(b.exposure_centroid_px)},
                     {"radius_px", b.radius_px},
                     {"semi_axes_px", v2(b.semi_axes_px)},
                     {"bbox_px", {b.bbox_px[0], b.bbox_px[1], b.bbox_px[2], b.bbox_px[3]}}});
  }
  const Eigen::Matrix3d r = t.camera_from_pattern.linear();
  json rot = json::array();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      rot.push_back(r(i, j));
  return {{"width", t.width},
          {"height", t.height},
          {"format", vision::to_string(t.format)},
          {"seed", t.seed},
          {"pattern_present", t.pattern_present},
          {"balls", balls},
          {"pose",
           {{"camera_from_pattern",
             {{"rotation", rot}, {"translation_m", v3(t.camera_from_pattern.translation())}}},
            {"camera_in_pattern_m", v3(t.camera_in_pattern_m)},
            {"follower_in_pattern_m", v3(t.follower_in_pattern_m)},
            {"follower_in_paper_m", v3(geometry::pattern_to_paper(t.follower_in_pattern_m))},
            {"relative_yaw_rad", t.relative_yaw_rad}}},
          {"exposure_s", t.exposure_s},
          {"psf_sigma_px", t.psf_sigma_px},
          {"motion_blur_px", t.motion_blur_px},
          {"subframes", t.subframes},
          {"clutter_objects", t.clutter_objects}};
}

}  // namespace tandem::render
