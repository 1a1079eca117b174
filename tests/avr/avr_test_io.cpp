#include "avr_test_io.hpp"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>

namespace tandem {
namespace avrtest {

namespace {
constexpr unsigned long kBaud = 115200;
constexpr unsigned kUbrr = static_cast<unsigned>(F_CPU / (16ul * kBaud) - 1);
static_assert(F_CPU % (16ul * kBaud) == 0, "115200 baud must be exact at this clock");

void put(char c) {
  while ((UCSR0A & (1 << UDRE0)) == 0) {
  }
  UDR0 = static_cast<uint8_t>(c);
}
}  // namespace

void uart_init() {
  UBRR0H = static_cast<uint8_t>(kUbrr >> 8);
  UBRR0L = static_cast<uint8_t>(kUbrr & 0xFF);
  UCSR0A = 0;
  UCSR0B = (1 << TXEN0) | (1 << RXEN0);
  UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);  // 8N1
}

void uart_puts(const char* s) {
  while (*s != '\0')
    put(*s++);
  put('\r');
  put('\n');
}

void finish(bool pass) {
  uart_puts(pass ? "@@TANDEM-VERDICT PASS" : "@@TANDEM-VERDICT FAIL");
  UCSR0A = (1 << TXC0);  // clear, then wait until the last frame is out
  while ((UCSR0A & (1 << TXC0)) == 0) {
  }
  cli();
  set_sleep_mode(SLEEP_MODE_PWR_DOWN);
  sleep_enable();
  for (;;)
    sleep_cpu();  // simavr ends the run: sleeping with interrupts off
}

}  // namespace avrtest
}  // namespace tandem
