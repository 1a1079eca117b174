// Constant tables in program memory. On the AVR, plain `const` data is copied into
// SRAM at start-up, so every table and string lives in flash (PROGMEM) and is read
// with LPM; on the host the same code reads ordinary memory.
#pragma once

#include <stdint.h>

#if defined(__AVR__)
#include <avr/pgmspace.h>
#define TANDEM_FLASH PROGMEM
#else
#define TANDEM_FLASH
#endif

namespace tandem {
namespace leader {

inline uint8_t flash_u8(const uint8_t* p) {
#if defined(__AVR__)
  return pgm_read_byte(p);
#else
  return *p;
#endif
}

inline char flash_char(const char* p) {
#if defined(__AVR__)
  return static_cast<char>(pgm_read_byte(p));
#else
  return *p;
#endif
}

inline int16_t flash_i16(const int16_t* p) {
#if defined(__AVR__)
  return static_cast<int16_t>(pgm_read_word(p));
#else
  return *p;
#endif
}

inline int32_t flash_i32(const int32_t* p) {
#if defined(__AVR__)
  return static_cast<int32_t>(pgm_read_dword(p));
#else
  return *p;
#endif
}

}  // namespace leader
}  // namespace tandem
