// The waypoint list uploaded over the protocol (Waypoint messages, index 0..count-1 in
// order; index 0 starts a new list). Kept in RAM only: a list is a one-flight thing.
#pragma once

#include <stdint.h>

#include "tandem/angle16.hpp"
#include "tandem/messages.hpp"
#include "tandem/units.hpp"

namespace tandem {
namespace leader {

struct WaypointEntry {
  int16_t x_mm = 0;  // world position
  int16_t y_mm = 0;
  int16_t alt_mm = 0;
  Angle16 yaw;              // world yaw on arrival
  uint16_t speed_mm_s = 0;  // 0: the speed_mm_s parameter
  uint16_t hold_ms = 0;     // time to hold on arrival
};

class WaypointList {
 public:
  static constexpr uint8_t kCapacity = 16;
  // Accepted ranges of an uploaded waypoint (|x|, |y| <= 16 m keeps segment lengths
  // and their squares within 32 bits).
  static constexpr int16_t kMaxXyMm = 16000;
  static constexpr int16_t kMinAltMm = 300;
  static constexpr int16_t kMaxAltMm = 3000;
  static constexpr int16_t kMaxSpeedMmS = 2000;

  // Ok, Rejected (out of order), or OutOfRange (count over capacity, bad value).
  msg::AckStatus accept(const msg::Waypoint& w);
  void clear() {
    count_ = 0;
    expected_ = 0;
  }
  // Complete when every announced waypoint arrived.
  bool complete() const { return expected_ != 0 && count_ == expected_; }
  uint8_t size() const { return count_; }
  const WaypointEntry& operator[](uint8_t i) const { return entries_[i]; }

 private:
  WaypointEntry entries_[kCapacity];
  uint8_t count_ = 0;
  uint8_t expected_ = 0;
};

}  // namespace leader
}  // namespace tandem
