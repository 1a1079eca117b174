// Outgoing serial frames, bounded so a slow serial side never blocks or grows the
// proxy: one frame in flight (written to the end before the next starts), one pending
// NavState slot where the newest replaces an unsent older one, and a small FIFO for
// Heartbeat/Text frames that drops its oldest entry when full. Every drop is counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

namespace tandem::proxy {

class SerialOutQueue {
 public:
  static constexpr size_t kOtherCapacity = 8;

  void push_navstate(const uint8_t* frame, size_t n, uint64_t rx_us);
  void push_other(const uint8_t* frame, size_t n);

  // Bytes of the frame to write next (nullptr when idle).
  const uint8_t* peek(size_t* n);
  // `n` bytes of peek() were written. Returns true when that finished a NavState frame;
  // *rx_us is then the reception time of its navdata packet.
  bool consume(size_t n, uint64_t* rx_us);

  bool idle() const { return inflight_.empty() && !nav_pending_ && other_.empty(); }
  uint32_t dropped_navstate() const { return dropped_nav_; }
  uint32_t dropped_other() const { return dropped_other_; }
  uint32_t dropped() const { return dropped_nav_ + dropped_other_; }

 private:
  void load_next();
  std::vector<uint8_t> inflight_;
  size_t inflight_pos_ = 0;
  bool inflight_is_nav_ = false;
  uint64_t inflight_rx_us_ = 0;
  std::vector<uint8_t> nav_;
  bool nav_pending_ = false;
  uint64_t nav_rx_us_ = 0;
  std::deque<std::vector<uint8_t>> other_;
  uint32_t dropped_nav_ = 0, dropped_other_ = 0;
};

}  // namespace tandem::proxy
