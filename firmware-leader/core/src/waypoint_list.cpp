#include "tandem/leader/waypoint_list.hpp"

#include "tandem/leader/angles.hpp"

namespace tandem {
namespace leader {

namespace {
bool within(int16_t v, int16_t lo, int16_t hi) {
  return v >= lo && v <= hi;
}
}  // namespace

msg::AckStatus WaypointList::accept(const msg::Waypoint& w) {
  if (w.count == 0 || w.count > kCapacity || w.index >= w.count) return msg::AckStatus::OutOfRange;
  if (w.index == 0) {
    count_ = 0;
    expected_ = w.count;
  } else if (w.count != expected_ || w.index != count_) {
    return msg::AckStatus::Rejected;
  }
  const int16_t alt = w.alt_mm.raw();
  const int16_t speed = w.speed_mm_s.raw();
  const int16_t x = w.x_mm.raw();
  const int16_t y = w.y_mm.raw();
  if (!within(alt, kMinAltMm, kMaxAltMm) || !within(speed, 0, kMaxSpeedMmS) ||
      !within(x, -kMaxXyMm, kMaxXyMm) || !within(y, -kMaxXyMm, kMaxXyMm))
    return msg::AckStatus::OutOfRange;
  WaypointEntry& e = entries_[count_];
  e.x_mm = x;
  e.y_mm = y;
  e.alt_mm = alt;
  e.yaw = angle_from_mrad(w.yaw_mrad.raw());
  e.speed_mm_s = static_cast<uint16_t>(speed);
  e.hold_ms = w.hold_ms.raw();
  ++count_;
  return msg::AckStatus::Ok;
}

}  // namespace leader
}  // namespace tandem
