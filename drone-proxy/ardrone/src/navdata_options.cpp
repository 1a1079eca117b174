#include "tandem/ardrone/navdata_options.hpp"

namespace tandem::ardrone {

namespace {
struct OptionInfo {
  const char* name;
  uint16_t size;
};
// Tags 0..27 in order (SDK navdata_keys.h; sizes of SDK 2.0.1).
constexpr OptionInfo kOptions[] = {
    {"demo", 148},
    {"time", 8},
    {"raw_measures", 52},
    {"phys_measures", 46},
    {"gyros_offsets", 16},
    {"euler_angles", 12},
    {"references", 88},
    {"trims", 16},
    {"rc_references", 24},
    {"pwm", 76},
    {"altitude", 56},
    {"vision_raw", 16},
    {"vision_of", 44},
    {"vision", 92},
    {"vision_perf", 108},
    {"trackers_send", 364},
    {"vision_detect", 328},
    {"watchdog", 8},
    {"adc_data_frame", 40},
    {"video_stream", 65},
    {"games", 12},
    {"pressure_raw", 18},
    {"magneto", 75},
    {"wind_speed", 56},
    {"kalman_pressure", 72},
    {"hdvideo_stream", 32},
    {"wifi", 8},
    {"gps", 0},
};
}  // namespace

const char* option_name(uint16_t t) {
  if (t == tag::kChecksum) return "checksum";
  return t < sizeof kOptions / sizeof kOptions[0] ? kOptions[t].name : nullptr;
}

uint16_t option_wire_size(uint16_t t) {
  if (t == tag::kChecksum) return kChecksumSize;
  return t < sizeof kOptions / sizeof kOptions[0] ? kOptions[t].size : 0;
}

}  // namespace tandem::ardrone
