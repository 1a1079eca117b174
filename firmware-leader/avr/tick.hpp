// The firmware's only time base: Timer1 in CTC mode, 100 Hz (exact at 14.7456 MHz).
#pragma once

#include <stdint.h>

namespace tandem {
namespace leader_avr {
namespace tick {

constexpr uint16_t kPeriodMs = 10;

void init();
// Milliseconds since init(), in kPeriodMs steps; wraps after 49.7 days.
uint32_t now_ms();

}  // namespace tick
}  // namespace leader_avr
}  // namespace tandem
