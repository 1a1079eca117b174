#include "tandem/sitl/line_tap.hpp"

#include <algorithm>

namespace tandem::sitl {

std::string LineTap::key(const Receiver& r) {
  std::string k;
  k += char(r.id());
  k += char(r.seq());
  k.append(reinterpret_cast<const char*>(r.payload()), r.payload_len());
  return k;
}

void LineTap::pass(uint8_t* data, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (!before_.push(data[i])) continue;
    ++c_.frames_sent;
    ++sent_[before_.id()];
    recent_.push_back(key(before_));
    if (recent_.size() > 256) recent_.pop_front();
    if (on_sent_) on_sent_(before_);
  }
  const uint64_t flipped = flipper_.bits_flipped();
  flipper_.apply(data, n);
  c_.bits_flipped += flipper_.bits_flipped() - flipped;
  for (size_t i = 0; i < n; ++i) {
    const bool ok = after_.push(data[i]);
    c_.frames_rejected = after_.errors();
    if (!ok) continue;
    if (std::find(recent_.begin(), recent_.end(), key(after_)) == recent_.end()) {
      ++c_.frames_forged;
      continue;
    }
    ++c_.frames_delivered;
    ++delivered_[after_.id()];
  }
}

}  // namespace tandem::sitl
