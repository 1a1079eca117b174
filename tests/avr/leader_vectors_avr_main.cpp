// The leader-core test vectors on the AVR; output goes to UART0.
#include "../vectors/leader_vectors.hpp"
#include "avr_test_io.hpp"

namespace {
class UartSink final : public tandem::leader_vectors::Sink {
 public:
  void line(const char* text) override { tandem::avrtest::uart_puts(text); }
};
}  // namespace

int main() {
  tandem::avrtest::uart_init();
  UartSink sink;
  tandem::leader_vectors::run_all(sink);
  tandem::avrtest::finish(true);
}
