// The test-vector helpers, one copy for every vector program (tests/vectors, run natively,
// under qemu-arm and under simavr): deterministic inputs, a CRC-16 digest of the results
// and the "group <name> n=<count> crc=<crc16>" line. Freestanding C++14 like common/
// (avr-g++ 5.4: no std headers, no printf, 16-bit int), so the three targets print the
// same bytes.
#pragma once

#include <stdint.h>

#include "tandem/crc16.hpp"

namespace tandem {
namespace test {

// Where a vector program writes its lines (stdout on a hosted target, UART0 on the AVR).
class Sink {
 public:
  virtual void line(const char* text) = 0;

 protected:
  ~Sink() = default;
};

// Runs the vector suite linked into the program (tests/vectors/common_vectors.cpp or
// leader_vectors.cpp); returns the number of failed self-checks.
int run_vectors(Sink& out);

// Deterministic inputs: xorshift32 with a fixed seed per group.
class Rng {
 public:
  explicit Rng(uint32_t seed) : s_(seed) {}
  uint32_t next() {
    s_ ^= s_ << 13;
    s_ ^= s_ >> 17;
    s_ ^= s_ << 5;
    return s_;
  }
  int16_t i16() { return static_cast<int16_t>(static_cast<uint16_t>(next() >> 16) - 32768); }
  int32_t i32() {
    const uint32_t u = next();
    return u >= 0x80000000ul ? -static_cast<int32_t>(~u) - 1 : static_cast<int32_t>(u);
  }
  // A signed value with a random magnitude of 0..max_bits bits, so small and large both occur.
  int32_t scaled(uint8_t max_bits) {
    const uint8_t bits = static_cast<uint8_t>(next() % (max_bits + 1u));
    const int32_t v = i32();
    return bits >= 31 ? v : v % (static_cast<int32_t>(1) << bits);
  }
  // Uniform in lo..hi (both included).
  int16_t range(int16_t lo, int16_t hi) {
    return static_cast<int16_t>(lo +
                                static_cast<int32_t>(next() % static_cast<uint32_t>(hi - lo + 1)));
  }

 private:
  uint32_t s_;
};

// CRC-16 digest of a stream of results, fed least significant byte first; counts both the
// values fed (the common vectors print that) and the bytes (the leader vectors do).
class Digest {
 public:
  void u8(uint8_t v) {
    byte(v);
    ++values_;
  }
  void u16(uint16_t v) {
    byte(static_cast<uint8_t>(v & 0xFFu));
    byte(static_cast<uint8_t>(v >> 8));
    ++values_;
  }
  void u32(uint32_t v) {
    for (uint8_t i = 0; i < 4; ++i)
      byte(static_cast<uint8_t>((v >> (8 * i)) & 0xFFu));
    ++values_;
  }
  void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  uint16_t crc() const { return crc_; }
  uint32_t values() const { return values_; }
  uint32_t bytes() const { return bytes_; }

 private:
  void byte(uint8_t v) {
    crc_ = crc16_update(crc_, v);
    ++bytes_;
  }
  uint16_t crc_ = kCrc16Init;
  uint32_t values_ = 0;
  uint32_t bytes_ = 0;
};

// Minimal formatting into a fixed buffer (no printf on the AVR); longer text is cut.
class Line {
 public:
  Line& str(const char* s) {
    while (*s != '\0')
      put(*s++);
    return *this;
  }
  Line& hex(uint32_t v, uint8_t digits) {
    for (int8_t i = static_cast<int8_t>(digits - 1); i >= 0; --i) {
      const uint8_t d = static_cast<uint8_t>((v >> (4 * i)) & 0xFu);
      put(static_cast<char>(d < 10 ? '0' + d : 'a' + d - 10));
    }
    return *this;
  }
  Line& dec(int32_t v) {
    char tmp[12];
    uint8_t k = 0;
    uint32_t u = v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
    do {
      tmp[k++] = static_cast<char>('0' + u % 10u);
      u /= 10u;
    } while (u != 0 && k < sizeof tmp);
    if (v < 0) put('-');
    while (k > 0)
      put(tmp[--k]);
    return *this;
  }
  const char* c_str() const { return buf_; }

 private:
  void put(char c) {
    if (n_ < sizeof buf_ - 1) {
      buf_[n_++] = c;
      buf_[n_] = '\0';
    }
  }
  char buf_[72] = {};
  uint8_t n_ = 0;
};

// The one result line of a group: "group <name> n=<count> crc=<4 hex digits>".
inline void print_group(Sink& out, const char* name, uint32_t count, uint16_t crc) {
  Line l;
  l.str("group ").str(name).str(" n=").dec(static_cast<int32_t>(count)).str(" crc=").hex(crc, 4);
  out.line(l.c_str());
}

}  // namespace test
}  // namespace tandem
