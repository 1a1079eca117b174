// Waypoint lists for the leader's tests and benchmarks (trajectory unit tests, firmware in
// the loop, bench_firmware): one spec per point, in the units of msg::Waypoint's fields.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tandem/messages.hpp"

namespace tandem::test {

struct WaypointSpec {
  int16_t x_mm = 0, y_mm = 0, alt_mm = 0, yaw_mrad = 0;
  int16_t speed_mm_s = 0;  // 0: the SpeedMmS parameter's
  uint16_t hold_ms = 0;
};

// The upload of `specs` as the host sends it: index 0.., count = specs.size().
inline std::vector<msg::Waypoint> waypoint_list(const std::vector<WaypointSpec>& specs) {
  std::vector<msg::Waypoint> out;
  for (size_t i = 0; i < specs.size(); ++i) {
    const WaypointSpec& s = specs[i];
    msg::Waypoint w;
    w.index = static_cast<uint8_t>(i);
    w.count = static_cast<uint8_t>(specs.size());
    w.x_mm = Millimetres16::from_raw(s.x_mm);
    w.y_mm = Millimetres16::from_raw(s.y_mm);
    w.alt_mm = Millimetres16::from_raw(s.alt_mm);
    w.yaw_mrad = Milliradians16::from_raw(s.yaw_mrad);
    w.speed_mm_s = MmPerS16::from_raw(s.speed_mm_s);
    w.hold_ms = Milliseconds16::from_raw(s.hold_ms);
    out.push_back(w);
  }
  return out;
}

}  // namespace tandem::test
