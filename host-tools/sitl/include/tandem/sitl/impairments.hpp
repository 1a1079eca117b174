// The impairments a SITL relay applies, seeded and pure: bit errors on a serial byte
// stream, loss and reordering of datagrams, and kernel-console noise text.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <optional>
#include <string>
#include <vector>

namespace tandem::sitl {

// SplitMix64: the same stream on every platform.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 1) {}
  uint64_t next();
  double uniform();  // [0, 1)

 private:
  uint64_t state_;
};

// Flips each bit independently with probability `ber` (the gaps between flipped bits
// are drawn geometrically, so a clean stream costs one draw per error).
class BitFlipper {
 public:
  BitFlipper(double ber, uint64_t seed);
  void apply(uint8_t* data, size_t size);
  uint64_t bits_seen() const { return bits_; }
  uint64_t bits_flipped() const { return flipped_; }

 private:
  uint64_t draw_gap();
  double ber_;
  Random rng_;
  uint64_t until_next_ = 0;  // clean bits before the next flip
  uint64_t bits_ = 0, flipped_ = 0;
};

// Datagram loss and reordering: each datagram is dropped with probability `loss`; of the
// rest, each is held back with probability `reorder` and released after the next one.
class PacketImpairment {
 public:
  PacketImpairment(double loss, double reorder, uint64_t seed);
  // The datagrams to deliver now, in order, for one arriving datagram.
  std::vector<std::vector<uint8_t>> on_datagram(std::vector<uint8_t> datagram);
  uint64_t seen() const { return seen_; }
  uint64_t dropped() const { return dropped_; }
  uint64_t reordered() const { return reordered_; }

 private:
  double loss_, reorder_;
  Random rng_;
  std::optional<std::vector<uint8_t>> held_;
  uint64_t seen_ = 0, dropped_ = 0, reordered_ = 0;
};

// Boot-log-like text as a Linux console prints it on the serial port (no 0x00 bytes).
std::string console_noise_line(Random& rng);

}  // namespace tandem::sitl
