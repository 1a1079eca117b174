#include "truth_labels.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tandem::cli {

std::string json_beside(const std::string& path) {
  const size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return path + ".json";
  return path.substr(0, dot) + ".json";
}

std::vector<LabelledBall> read_ball_labels(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": malformed JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("balls") || !j["balls"].is_array()) {
    throw std::runtime_error(path + ": expected an object with a \"balls\" array");
  }
  std::vector<LabelledBall> out;
  const bool pattern = !j.contains("pattern_present") || j["pattern_present"] == true;
  for (const auto& b : j["balls"]) {
    const char* key = b.contains("exposure_centroid_px") ? "exposure_centroid_px"
                      : b.contains("centre_px")          ? "centre_px"
                                                         : "center_px";
    if (!b.contains(key) || !b[key].is_array() || b[key].size() != 2 || !b.contains("radius_px") ||
        !b[key][0].is_number() || !b[key][1].is_number() || !b["radius_px"].is_number()) {
      throw std::runtime_error(path + ": each ball needs centre_px [x, y] and radius_px");
    }
    const bool visible =
        !b.contains("visible") || (b["visible"].is_boolean() && b["visible"].get<bool>());
    bool target = visible;
    if (b.contains("unoccluded_fraction") && b["unoccluded_fraction"].is_number() &&
        b.contains("in_image") && b["in_image"].is_boolean()) {
      target = b["in_image"].get<bool>() && b["unoccluded_fraction"].get<double>() >= 0.5;
    }
    out.push_back({b[key][0].get<double>(), b[key][1].get<double>(), b["radius_px"].get<double>(),
                   visible && pattern, target && pattern});
  }
  return out;
}

}  // namespace tandem::cli
