// The common-layer test vectors on the AVR; output goes to UART0.
#include "../vectors/common_vectors.hpp"
#include "avr_test_io.hpp"

namespace {
class UartSink final : public tandem::vectors::Sink {
 public:
  void line(const char* text) override { tandem::avrtest::uart_puts(text); }
};
}  // namespace

int main() {
  tandem::avrtest::uart_init();
  UartSink sink;
  const int failures = tandem::vectors::run_all(sink);
  tandem::avrtest::finish(failures == 0);
}
