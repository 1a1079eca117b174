// Fixed-size latency histogram (no allocation after construction): 1 us bins up to 1 ms,
// 100 us bins up to 100 ms, one overflow bin. The runtime records, per NavState frame,
// the time from its navdata datagram's reception to the frame's last byte written.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace tandem::proxy {

class LatencyHistogram {
 public:
  void add(uint64_t us) {
    size_t i;
    if (us < 1000) {
      i = static_cast<size_t>(us);
    } else if (us < 100000) {
      i = 1000 + static_cast<size_t>((us - 1000) / 100);
    } else {
      i = kBins - 1;
    }
    ++bins_[i];
    ++count_;
    if (us > max_) max_ = us;
  }
  uint64_t count() const { return count_; }
  uint64_t max_us() const { return max_; }
  // Upper edge of the bin holding quantile q (0..1), in microseconds; 0 when empty.
  uint64_t quantile_us(double q) const {
    if (count_ == 0) return 0;
    const uint64_t rank = static_cast<uint64_t>(q * static_cast<double>(count_ - 1)) + 1;
    uint64_t seen = 0;
    for (size_t i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (seen >= rank) return i < 1000 ? i + 1 : i < kBins - 1 ? 1000 + (i - 999) * 100 : max_;
    }
    return max_;
  }

 private:
  static constexpr size_t kBins = 1000 + 990 + 1;
  std::array<uint32_t, kBins> bins_{};
  uint64_t count_ = 0;
  uint64_t max_ = 0;
};

}  // namespace tandem::proxy
