// UART0 at 115200 8N1 (UBRR 7, exact at 14.7456 MHz) with interrupt-driven receive and
// transmit rings. The main loop reads received bytes and queues whole frames.
#pragma once

#include <stdint.h>

namespace tandem {
namespace leader_avr {
namespace uart {

void init();
// Next received byte, false when none is waiting.
bool read(uint8_t& b);
// Queues all `n` bytes, or none if they do not fit (the caller counts the drop).
bool write(const uint8_t* bytes, uint8_t n);
bool rx_pending();

}  // namespace uart
}  // namespace leader_avr
}  // namespace tandem
