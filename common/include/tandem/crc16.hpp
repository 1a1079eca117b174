// CRC-16/CCITT-FALSE: polynomial 0x1021 (x^16 + x^12 + x^5 + 1), initial value 0xFFFF,
// no reflection, no final XOR. Check value: crc16("123456789") == 0x29B1.
// Hamming distance 4 for frames up to 4095 bytes, far above our 64-byte frames.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace tandem {

constexpr uint16_t kCrc16Init = 0xFFFFu;

// One byte, table-free (no RAM table on the AVR); constexpr so that tables can be hashed
// at compile time. `unsigned` is at least 16 bits on every target, so the shifts are
// well defined where `int` is 16 bits.
constexpr uint16_t crc16_update(uint16_t crc, uint8_t byte) {
  unsigned x = ((static_cast<unsigned>(crc) >> 8) ^ byte) & 0xFFu;
  x ^= x >> 4;
  return static_cast<uint16_t>((static_cast<unsigned>(crc) << 8) ^ (x << 12) ^ (x << 5) ^ x);
}

inline uint16_t crc16(const uint8_t* data, size_t len, uint16_t crc = kCrc16Init) {
  for (size_t i = 0; i < len; ++i)
    crc = crc16_update(crc, data[i]);
  return crc;
}

}  // namespace tandem
