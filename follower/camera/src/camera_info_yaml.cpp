// ROS/OpenCV camera_info YAML, as written by camera_calibration and OpenCV's
// FileStorage-style tools: image_width, image_height, camera_matrix {rows, cols, data},
// distortion_model, distortion_coefficients {data}.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tandem/camera/camera_model.hpp"

namespace tandem::camera {

namespace {
[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

std::vector<double> matrix_data(const YAML::Node& node, const char* key, size_t min_size,
                                const std::string& source) {
  const YAML::Node m = node[key];
  if (!m) fail(source, std::string("missing '") + key + "'");
  const YAML::Node data = m.IsMap() ? m["data"] : m;
  if (!data || !data.IsSequence()) fail(source, std::string("'") + key + "' has no data list");
  std::vector<double> v;
  for (const auto& x : data) {
    v.push_back(x.as<double>());
    if (!std::isfinite(v.back()))
      fail(source, std::string("'") + key + "' holds a non-finite number");
  }
  if (v.size() < min_size) {
    fail(source, std::string("'") + key + "' needs at least " + std::to_string(min_size) +
                     " values, has " + std::to_string(v.size()));
  }
  return v;
}
}  // namespace

CameraModel parse_camera_info_yaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(source, "malformed YAML: " + std::string(e.what()));
  }
  if (!root.IsMap()) fail(source, "not a camera_info document (expected a mapping)");
  try {
    Intrinsics k;
    if (!root["image_width"] || !root["image_height"])
      fail(source, "missing image_width/image_height");
    k.width = root["image_width"].as<int>();
    k.height = root["image_height"].as<int>();
    // Plausible ranges: far beyond any real camera, so only garbage is refused.
    if (k.width <= 0 || k.height <= 0 || k.width > 16384 || k.height > 16384)
      fail(source, "image size must be 1..16384 pixels a side");
    const auto km = matrix_data(root, "camera_matrix", 9, source);
    k.fx = km[0];
    k.cx = km[2];
    k.fy = km[4];
    k.cy = km[5];
    const double f_max_px = 100.0 * std::max(k.width, k.height);  // a 0.6 deg field of view
    if (!(k.fx > 0) || !(k.fy > 0) || k.fx > f_max_px || k.fy > f_max_px)
      fail(source, "focal lengths must be in (0, " + std::to_string(int(f_max_px)) + "] px");
    if (k.cx < 0 || k.cx > k.width || k.cy < 0 || k.cy > k.height)
      fail(source, "principal point must lie inside the image");
    Distortion d;
    const std::string model =
        root["distortion_model"] ? root["distortion_model"].as<std::string>() : "plumb_bob";
    if (model != "plumb_bob" && model != "rational_polynomial") {
      fail(source, "unsupported distortion_model '" + model + "' (plumb_bob only)");
    }
    if (root["distortion_coefficients"]) {
      const auto dc = matrix_data(root, "distortion_coefficients", 4, source);
      d.k1 = dc[0];
      d.k2 = dc[1];
      d.p1 = dc[2];
      d.p2 = dc[3];
      d.k3 = dc.size() > 4 ? dc[4] : 0.0;
      for (double c : {d.k1, d.k2, d.p1, d.p2, d.k3})
        if (std::abs(c) > 1000) fail(source, "distortion coefficients must be within +-1000");
    }
    return CameraModel(k, d);
  } catch (const YAML::Exception& e) {
    fail(source, "bad value: " + std::string(e.what()));
  }
}

}  // namespace tandem::camera
