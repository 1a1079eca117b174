// Options shared by the vision verbs (render, detect, pose): the Bayer phase, the colour
// LUT, the detector's sub-pixel method and the YAML configuration files. Errors throw
// Failure naming the option or the file.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "frame_inputs.hpp"
#include "tandem/vision/color_lut.hpp"
#include "tandem/vision/detector.hpp"
#include "tandem/vision/pixel_format.hpp"
#include "verbs.hpp"

namespace tandem::cli {

// "--bayer": "" -> nullopt (the file's own phase), else RGGB, GRBG, GBRG or BGGR.
std::optional<vision::PixelFormat> parse_bayer_option(const std::string& text);
// "--lut": "" -> the built-in colour model, else a lut.bin from calibrate-color.
vision::ColorLut load_color_lut(const std::string& path);
// "--subpixel": chords or centroid.
vision::SubpixelMethod parse_subpixel_option(const std::string& text);

// "--camera" and "--pattern" of the verbs that run the detector alone (detect,
// calibrate-color): the detector the follower runs with that camera and marker
// (follower::detector_config_for); "" for the reference camera (f = 600 px) or the paper's
// triangle. A camera's image size is the frame size; with `size_given` (--size too) the two
// must agree. Errors are usage errors (exit 2).
vision::DetectorConfig detector_options(const std::string& camera, const std::string& pattern,
                                        vision::DetectorConfig base, bool size_given,
                                        imageio::FrameOptions* fo);

// A YAML file through one of the follower's parsers (parse(text, source), which throw
// std::runtime_error starting with the file name); failures are usage errors (exit 2).
template <class Parse>
auto load_yaml_file(const std::string& path, Parse parse, Exit exit_code = Exit::Usage) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const Failure& e) {
    throw Failure(e.what(), exit_code);
  }
  try {
    return parse(text, path);
  } catch (const std::runtime_error& e) {
    throw Failure(e.what(), exit_code);
  }
}

}  // namespace tandem::cli
