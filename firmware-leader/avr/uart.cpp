#include "uart.hpp"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "ring_buffer.hpp"

namespace tandem {
namespace leader_avr {
namespace uart {

namespace {
constexpr unsigned long kBaud = 115200;
static_assert(F_CPU % (16ul * kBaud) == 0, "115200 baud must be exact at this clock");
constexpr uint16_t kUbrr = static_cast<uint16_t>(F_CPU / (16ul * kBaud) - 1);

// 64 bytes hold two NavState frames (32 bytes each): 5.5 ms of line time.
Ring<64> rx_ring;
// 128 bytes hold one step's worst case: Command + TrajectoryStatus + Text + Heartbeat.
Ring<128> tx_ring;
}  // namespace

void init() {
  UBRR0H = static_cast<uint8_t>(kUbrr >> 8);
  UBRR0L = static_cast<uint8_t>(kUbrr & 0xFFu);
  UCSR0A = 0;                                            // no U2X
  UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);                // 8 data bits, no parity, 1 stop
  UCSR0B = (1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0);  // UDRIE0 when there is data
}

bool read(uint8_t& b) {
  return rx_ring.pop(b);
}

bool rx_pending() {
  return !rx_ring.empty();
}

bool write(const uint8_t* bytes, uint8_t n) {
  // Only the ISR takes bytes out, so free space can only grow after this check.
  if (tx_ring.free_space() < n) return false;
  for (uint8_t i = 0; i < n; ++i)
    tx_ring.push(bytes[i]);
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    UCSR0B |= (1 << UDRIE0);
  }
  return true;
}

}  // namespace uart
}  // namespace leader_avr
}  // namespace tandem

using namespace tandem::leader_avr::uart;

ISR(USART0_RX_vect) {
  // A byte that finds the ring full is dropped; the frame it belonged to then fails its
  // CRC and is counted by the receiver, like any corrupted frame.
  rx_ring.push(UDR0);
}

ISR(USART0_UDRE_vect) {
  uint8_t b;
  if (tx_ring.pop(b)) {
    UDR0 = b;
  } else {
    UCSR0B &= static_cast<uint8_t>(~(1 << UDRIE0));  // empty: stop until the next write
  }
}
