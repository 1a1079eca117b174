#include "reset_cause.hpp"

#include <avr/io.h>
#include <avr/wdt.h>

namespace {
uint8_t mcusr_copy __attribute__((section(".noinit")));

// Runs from .init3, before the C++ constructors and main(): RAM is not cleared yet,
// which is why the copy lives in .noinit.
extern "C" void tandem_save_reset_flags() __attribute__((naked, used, section(".init3")));
extern "C" void tandem_save_reset_flags() {
  mcusr_copy = MCUSR;
  MCUSR = 0;
  wdt_disable();
}
}  // namespace

namespace tandem {
namespace leader_avr {

leader::ResetCause reset_cause() {
  const uint8_t f = mcusr_copy;
  if ((f & (1 << PORF)) != 0) return leader::ResetCause::PowerOn;
  if ((f & (1 << BORF)) != 0) return leader::ResetCause::BrownOut;
  if ((f & (1 << WDRF)) != 0) return leader::ResetCause::Watchdog;
  if ((f & (1 << EXTRF)) != 0) return leader::ResetCause::External;
  return leader::ResetCause::Watchdog;
}

}  // namespace leader_avr
}  // namespace tandem
