// Single-producer single-consumer byte ring shared between an ISR and the main loop:
// each side writes only its own index, and 8-bit index accesses are atomic on the AVR.
#pragma once

#include <stdint.h>

namespace tandem {
namespace leader_avr {

template <uint8_t N>
class Ring {
  static_assert(N >= 2 && N <= 128 && (N & (N - 1)) == 0, "a power of two up to 128");

 public:
  // constexpr: rings are constant-initialised (no start-up code).
  constexpr Ring() : buf_(), head_(0), tail_(0) {}
  // Holds up to N - 1 bytes.
  bool push(uint8_t b) {
    const uint8_t h = head_;
    const uint8_t next = static_cast<uint8_t>((h + 1u) & (N - 1u));
    if (next == tail_) return false;
    buf_[h] = b;
    head_ = next;
    return true;
  }
  bool pop(uint8_t& b) {
    const uint8_t t = tail_;
    if (t == head_) return false;
    b = buf_[t];
    tail_ = static_cast<uint8_t>((t + 1u) & (N - 1u));
    return true;
  }
  uint8_t free_space() const { return static_cast<uint8_t>((tail_ - head_ - 1u) & (N - 1u)); }
  bool empty() const { return head_ == tail_; }

 private:
  uint8_t buf_[N];
  volatile uint8_t head_;  // written by the producer only
  volatile uint8_t tail_;  // written by the consumer only
};

}  // namespace leader_avr
}  // namespace tandem
