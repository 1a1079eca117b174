// A latency in the loop: items pushed at a time come out `delay_us` later, in order.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <deque>
#include <utility>

namespace tandem::sim {

template <typename T>
class DelayLine {
 public:
  explicit DelayLine(uint64_t delay_us = 0) : delay_us_(delay_us) {}
  void push(uint64_t now_us, T item) { q_.emplace_back(now_us + delay_us_, std::move(item)); }
  // The next item due at or before now_us, if any.
  bool pop(uint64_t now_us, T* out) {
    if (q_.empty() || q_.front().first > now_us) return false;
    *out = std::move(q_.front().second);
    q_.pop_front();
    return true;
  }
  uint64_t delay_us() const { return delay_us_; }
  size_t size() const { return q_.size(); }

 private:
  uint64_t delay_us_;
  std::deque<std::pair<uint64_t, T>> q_;
};

}  // namespace tandem::sim
