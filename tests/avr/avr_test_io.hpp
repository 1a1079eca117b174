// Minimal I/O for AVR test programs run under simavr: polled UART0 at 115200 8N1 and
// the verdict protocol of host-tools/avrsim (a "@@TANDEM-VERDICT ..." line, then stop).
#pragma once

namespace tandem {
namespace avrtest {

void uart_init();
void uart_puts(const char* s);
// Prints the verdict line, waits for the last bit to leave, stops the CPU.
[[noreturn]] void finish(bool pass);

}  // namespace avrtest
}  // namespace tandem
