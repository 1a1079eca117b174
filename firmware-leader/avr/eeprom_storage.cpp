#include "eeprom_storage.hpp"

#include <avr/eeprom.h>
#include <avr/wdt.h>

namespace tandem {
namespace leader_avr {

uint8_t EepromStorage::read(uint16_t address) {
  return eeprom_read_byte(reinterpret_cast<const uint8_t*>(kBase + address));
}

void EepromStorage::write(uint16_t address, uint8_t value) {
  wdt_reset();  // a full image takes longer than the watchdog timeout
  eeprom_update_byte(reinterpret_cast<uint8_t*>(kBase + address), value);
}

}  // namespace leader_avr
}  // namespace tandem
