// Leader firmware main loop: bytes from UART0 into the leader core, frames from the core
// to UART0, a 100 Hz tick for time, the watchdog, idle sleep between events.
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

#include "eeprom_storage.hpp"
#include "reset_cause.hpp"
#include "tandem/leader/leader.hpp"
#include "tick.hpp"
#include "timing_pins.hpp"
#include "uart.hpp"

namespace {

using namespace tandem;

class UartSink final : public leader::FrameSink {
 public:
  bool send(const uint8_t* bytes, uint8_t len) override {
    return leader_avr::uart::write(bytes, len);
  }
};

UartSink sink;
leader_avr::EepromStorage storage;
leader::Leader app;

// Sleeps until the next interrupt unless a byte is already waiting (no lost wake-up:
// interrupts are re-enabled by the instruction before SLEEP).
void idle(uint32_t polled_ms) {
  cli();
  if (!leader_avr::uart::rx_pending() && leader_avr::tick::now_ms() == polled_ms) {
    sleep_enable();
    sei();
    sleep_cpu();
    sleep_disable();
  }
  sei();
}

}  // namespace

int main() {
  const leader::ResetCause cause = leader_avr::reset_cause();
  leader_avr::pins::init();
  leader_avr::uart::init();
  leader_avr::tick::init();
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();
  // 120 ms: a hung loop is reset well within the 200 ms stale-navdata failsafe of the
  // proxy side; the loop itself runs at least every 10 ms (the tick).
  wdt_enable(WDTO_120MS);
  app.boot(cause, leader_avr::tick::now_ms(), sink, storage);
  uint32_t polled_ms = 0xFFFFFFFFu;
  for (;;) {
    wdt_reset();
    uint8_t b;
    bool handled = false;
    uint32_t now = leader_avr::tick::now_ms();  // once per burst: a tick is 10 ms
    while (leader_avr::uart::read(b)) {
      leader_avr::pins::decode_begin();
      const bool navstate = app.feed(b, now);
      leader_avr::pins::decode_end();
      if (navstate) {
        leader_avr::pins::control_begin();
        app.control_step(now);
        leader_avr::pins::control_end();
        handled = true;
      }
    }
    now = leader_avr::tick::now_ms();
    if (handled || now != polled_ms) {
      app.poll(now);
      polled_ms = now;
    }
    idle(polled_ms);
  }
}
