#include "vision_options.hpp"

#include <vector>

#include "tandem/camera/camera_model.hpp"
#include "tandem/follower/detector_config.hpp"
#include "tandem/geometry/marker_pattern.hpp"

namespace tandem::cli {

std::optional<vision::PixelFormat> parse_bayer_option(const std::string& text) {
  if (text.empty()) return std::nullopt;
  vision::PixelFormat f;
  if (!vision::parse_pixel_format(text, &f) || !vision::is_bayer(f)) {
    throw Failure("--bayer: unknown Bayer phase '" + text + "' (RGGB, GRBG, GBRG, BGGR)",
                  Exit::Usage);
  }
  return f;
}

vision::ColorLut load_color_lut(const std::string& path) {
  if (path.empty()) return vision::ColorLut::from_model(vision::ColorModel{});
  // A bad --lut is a usage error (exit 2), reported before any frame is read.
  std::vector<uint8_t> bytes;
  try {
    bytes = read_binary_file(path);
  } catch (const Failure& e) {
    throw Failure(e.what(), Exit::Usage);
  }
  try {
    return vision::decode_lut(bytes.data(), bytes.size(), path);
  } catch (const std::runtime_error& e) {
    throw Failure(e.what(), Exit::Usage);
  }
}

vision::SubpixelMethod parse_subpixel_option(const std::string& text) {
  if (text == "chords") return vision::SubpixelMethod::Chords;
  if (text == "centroid") return vision::SubpixelMethod::Centroid;
  throw Failure("--subpixel: expected chords or centroid, got '" + text + "'", Exit::Usage);
}

vision::DetectorConfig detector_options(const std::string& camera, const std::string& pattern,
                                        vision::DetectorConfig base, bool size_given,
                                        imageio::FrameOptions* fo) {
  camera::CameraModel cam = camera::CameraModel::reference();
  geometry::MarkerPattern marker = geometry::MarkerPattern::paper();
  if (!pattern.empty()) marker = load_yaml_file(pattern, geometry::parse_pattern_yaml);
  if (!camera.empty()) {
    cam = load_yaml_file(camera, camera::parse_camera_info_yaml);
    const int w = cam.intrinsics().width, h = cam.intrinsics().height;
    if (size_given && (w != fo->width || h != fo->height)) {
      throw Failure("--size " + std::to_string(fo->width) + "x" + std::to_string(fo->height) +
                        " disagrees with " + camera + " (" + std::to_string(w) + "x" +
                        std::to_string(h) + ")",
                    Exit::Usage);
    }
    fo->width = w;
    fo->height = h;
  }
  try {
    return follower::detector_config_for(cam, marker, base);
  } catch (const std::invalid_argument& e) {
    throw Failure((pattern.empty() ? std::string("pattern") : pattern) + ": " + e.what(),
                  Exit::Usage);
  }
}

}  // namespace tandem::cli
