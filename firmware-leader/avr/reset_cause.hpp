// Why the MCU started: MCUSR, saved and cleared before main() (a watchdog reset leaves
// the watchdog running at its shortest timeout, so it is switched off first).
#pragma once

#include "tandem/leader/mission.hpp"

namespace tandem {
namespace leader_avr {

// PORF -> power-on, else BORF -> brown-out, else WDRF -> watchdog, else EXTRF ->
// external; no flag at all (a jump to the reset vector) counts as a watchdog reset, so
// it takes the same safe path.
leader::ResetCause reset_cause();

}  // namespace leader_avr
}  // namespace tandem
