// CRC-16/CCITT-FALSE: polynomial 0x1021 (x^16 + x^12 + x^5 + 1), initial value 0xFFFF,
// no reflection, no final XOR. Check value: crc16("123456789") == 0x29B1.
// Hamming distance 4 for frames up to 4095 bytes, far above our 64-byte frames.
#pragma once

#include <stddef.h>
#include <stdint.h>

#if defined(__AVR__)
#include <util/crc16.h>
// Inlined even where -finline-limit is small (it is a few instructions of assembler).
static inline uint16_t _crc_xmodem_update(uint16_t, uint8_t) __attribute__((always_inline));
#define TANDEM_CRC16_BYTE_ATTR __attribute__((noinline))  // one copy in flash
#else
#define TANDEM_CRC16_BYTE_ATTR
#endif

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

// One byte at run time: crc16_update, or on the AVR avr-libc's hand-written
// _crc_xmodem_update (the same CRC: polynomial 0x1021, MSB first; the initial value is
// the caller's) in half the cycles.
TANDEM_CRC16_BYTE_ATTR inline uint16_t crc16_byte(uint16_t crc, uint8_t byte) {
#if defined(__AVR__)
  return _crc_xmodem_update(crc, byte);
#else
  return crc16_update(crc, byte);
#endif
}

// A buffer, at run time.
inline uint16_t crc16(const uint8_t* data, size_t len, uint16_t crc = kCrc16Init) {
  for (size_t i = 0; i < len; ++i)
    crc = crc16_byte(crc, data[i]);
  return crc;
}

}  // namespace tandem
