// Distribution of capture -> Command latency, in a fixed histogram (10 µs bins up to
// 200 ms, one overflow bin): constant memory and no allocation per frame.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <vector>

namespace tandem::follower::runtime {

class LatencyStats {
 public:
  static constexpr uint64_t kBinUs = 10;
  static constexpr size_t kBins = 20000;  // 200 ms
  LatencyStats() : bins_(kBins + 1, 0) {}
  void add(uint64_t latency_us) {
    const uint64_t b = latency_us / kBinUs;
    ++bins_[b < kBins ? b : kBins];
    ++count_;
    if (latency_us > max_us_) max_us_ = latency_us;
  }
  uint64_t count() const { return count_; }
  uint64_t max_us() const { return max_us_; }
  // The upper edge of the bin holding quantile q (0..1), µs; 0 when empty.
  uint64_t quantile_us(double q) const {
    if (count_ == 0) return 0;
    const uint64_t rank = uint64_t(q * double(count_ - 1)) + 1;
    uint64_t seen = 0;
    for (size_t b = 0; b <= kBins; ++b) {
      seen += bins_[b];
      if (seen >= rank) return b < kBins ? (b + 1) * kBinUs : max_us_;
    }
    return max_us_;
  }

 private:
  std::vector<uint32_t> bins_;
  uint64_t count_ = 0, max_us_ = 0;
};

}  // namespace tandem::follower::runtime
