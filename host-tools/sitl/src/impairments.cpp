#include "tandem/sitl/impairments.hpp"

#include <cmath>
#include <cstdio>

namespace tandem::sitl {

uint64_t Random::next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Random::uniform() {
  return double(next() >> 11) * 0x1.0p-53;
}

BitFlipper::BitFlipper(double ber, uint64_t seed) : ber_(ber), rng_(seed) {
  until_next_ = draw_gap();
}

uint64_t BitFlipper::draw_gap() {
  if (ber_ <= 0) return UINT64_MAX;
  // Geometric: the number of clean bits before the next error.
  const double u = 1.0 - rng_.uniform();
  return uint64_t(std::floor(std::log(u) / std::log1p(-ber_)));
}

void BitFlipper::apply(uint8_t* data, size_t size) {
  uint64_t bit = 0;
  const uint64_t total = uint64_t(size) * 8;
  bits_ += total;
  if (ber_ <= 0) return;
  while (total - bit > until_next_) {
    bit += until_next_;
    data[bit / 8] ^= uint8_t(1u << (bit % 8));
    ++flipped_;
    ++bit;
    until_next_ = draw_gap();
  }
  until_next_ -= total - bit;
}

PacketImpairment::PacketImpairment(double loss, double reorder, uint64_t seed)
    : loss_(loss), reorder_(reorder), rng_(seed) {}

std::vector<std::vector<uint8_t>> PacketImpairment::on_datagram(std::vector<uint8_t> d) {
  ++seen_;
  std::vector<std::vector<uint8_t>> out;
  if (rng_.uniform() < loss_) {
    ++dropped_;
    return out;
  }
  if (!held_ && rng_.uniform() < reorder_) {
    held_ = std::move(d);
    ++reordered_;
    return out;
  }
  out.push_back(std::move(d));
  if (held_) {
    out.push_back(std::move(*held_));
    held_.reset();
  }
  return out;
}

std::string console_noise_line(Random& rng) {
  static const char* const kLines[] = {
      "Freeing init memory: 100K\r\n",
      "usb 1-1: new high speed USB device using musb_hdrc and address 2\r\n",
      "ar6000_avail: name=wlan0 hifdevice=0xc7e5c000, dev=0xc7c20000 (0), ar=0xc8902000\r\n",
      "BUG: soft lockup - CPU#0 stuck for 61s! [program.elf:1234]\r\n",
      "nf_conntrack: automatic helper assignment is deprecated\r\n",
      "# \x1b[0m\x1b[01;34m/data/video\x1b[0m\r\n"};
  const size_t n = sizeof kLines / sizeof kLines[0];
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%6u.%06u] ", unsigned(rng.next() % 100000),
                unsigned(rng.next() % 1000000));
  return stamp + std::string(kLines[rng.next() % n]);
}

}  // namespace tandem::sitl
