#include "tick.hpp"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace tandem {
namespace leader_avr {
namespace tick {

namespace {
constexpr unsigned long kPrescaler = 64;
constexpr unsigned long kHz = 1000ul / kPeriodMs;
static_assert(F_CPU % (kPrescaler * kHz) == 0, "the tick must be exact at this clock");
constexpr uint16_t kOcr = static_cast<uint16_t>(F_CPU / (kPrescaler * kHz) - 1);  // 2303
volatile uint32_t ms = 0;
}  // namespace

void init() {
  TCCR1A = 0;
  OCR1A = kOcr;
  TCNT1 = 0;
  TCCR1B = (1 << WGM12) | (1 << CS11) | (1 << CS10);  // CTC on OCR1A, clk/64
  TIMSK1 = (1 << OCIE1A);
}

uint32_t now_ms() {
  uint32_t v;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    v = ms;
  }
  return v;
}

}  // namespace tick
}  // namespace leader_avr
}  // namespace tandem

ISR(TIMER1_COMPA_vect) {
  tandem::leader_avr::tick::ms += tandem::leader_avr::tick::kPeriodMs;
}
