#include "tandem/proxy/serial_out_queue.hpp"

namespace tandem::proxy {

void SerialOutQueue::push_navstate(const uint8_t* frame, size_t n, uint64_t rx_us) {
  if (nav_pending_) ++dropped_nav_;  // newest wins
  nav_.assign(frame, frame + n);
  nav_pending_ = true;
  nav_rx_us_ = rx_us;
}

void SerialOutQueue::push_other(const uint8_t* frame, size_t n) {
  if (other_.size() >= kOtherCapacity) {
    other_.pop_front();
    ++dropped_other_;
  }
  other_.emplace_back(frame, frame + n);
}

void SerialOutQueue::load_next() {
  inflight_.clear();
  inflight_pos_ = 0;
  inflight_is_nav_ = false;
  // Heartbeat/Text first: they are rare and small, so NavState cannot starve them.
  if (!other_.empty()) {
    inflight_ = std::move(other_.front());
    other_.pop_front();
  } else if (nav_pending_) {
    inflight_.swap(nav_);
    nav_pending_ = false;
    inflight_is_nav_ = true;
    inflight_rx_us_ = nav_rx_us_;
  }
}

const uint8_t* SerialOutQueue::peek(size_t* n) {
  if (inflight_pos_ >= inflight_.size()) load_next();
  *n = inflight_.size() - inflight_pos_;
  return *n ? inflight_.data() + inflight_pos_ : nullptr;
}

bool SerialOutQueue::consume(size_t n, uint64_t* rx_us) {
  inflight_pos_ += n;
  if (inflight_pos_ < inflight_.size() || inflight_.empty()) return false;
  const bool nav = inflight_is_nav_;
  if (nav && rx_us) *rx_us = inflight_rx_us_;
  inflight_.clear();
  inflight_pos_ = 0;
  inflight_is_nav_ = false;
  return nav;
}

}  // namespace tandem::proxy
