// Parameter storage in the AVR's EEPROM. The image starts at kBase, leaving the first
// bytes unused (address 0 is the classic victim of writes during brown-out).
#pragma once

#include "tandem/leader/params.hpp"

namespace tandem {
namespace leader_avr {

class EepromStorage final : public leader::ParamStorage {
 public:
  static constexpr uint16_t kBase = 16;
  uint8_t read(uint16_t address) override;
  // Blocking (about 3.4 ms per changed byte); unchanged bytes are not rewritten.
  void write(uint16_t address, uint8_t value) override;
};

}  // namespace leader_avr
}  // namespace tandem
