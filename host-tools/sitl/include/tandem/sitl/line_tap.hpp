// One direction of a serial line as the SITL relays carry it: decodes the frames sent,
// applies the bit errors, decodes again what the receiver will get, and counts frames
// rejected (CRC/COBS/schema) and frames "forged" (accepted, yet never sent). No I/O.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <deque>
#include <functional>
#include <string>

#include "tandem/link.hpp"
#include "tandem/sitl/impairments.hpp"
#include "tandem/sitl/status.hpp"

namespace tandem::sitl {

class LineTap {
 public:
  LineTap(double ber, uint64_t seed) : flipper_(ber, seed) {}
  // Called for each frame the sender sent (before the bit errors): id and the Receiver.
  void on_sent(std::function<void(Receiver&)> f) { on_sent_ = std::move(f); }
  // Passes `n` bytes through the line, flipping bits in place.
  void pass(uint8_t* data, size_t n);
  const LineCounters& counters() const { return c_; }
  uint64_t delivered_of(msg::MsgId id) const { return delivered_[uint8_t(id)]; }
  uint64_t sent_of(msg::MsgId id) const { return sent_[uint8_t(id)]; }

 private:
  BitFlipper flipper_;
  Receiver before_, after_;
  std::function<void(Receiver&)> on_sent_;
  std::deque<std::string> recent_;  // id, seq and payload of the last frames sent
  LineCounters c_;
  uint64_t delivered_[256] = {}, sent_[256] = {};
  static std::string key(const Receiver& r);
};

}  // namespace tandem::sitl
