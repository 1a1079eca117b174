// libFuzzer target: the follower's YAML loaders (camera_info, marker pattern, camera
// mount). Errors are exceptions with a message; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "tandem/camera/camera_model.hpp"
#include "tandem/geometry/marker_pattern.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)tandem::camera::parse_camera_info_yaml(text, "fuzz.yaml");
  } catch (const std::runtime_error&) {
  }
  try {
    (void)tandem::geometry::parse_pattern_yaml(text, "fuzz.yaml");
  } catch (const std::runtime_error&) {
  }
  try {
    (void)tandem::geometry::parse_mount_yaml(text, "fuzz.yaml");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
