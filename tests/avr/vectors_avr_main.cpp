// A vector suite (common_vectors.cpp or leader_vectors.cpp, whichever is linked) on the
// AVR; output goes to UART0.
#include "avr_test_io.hpp"
#include "tandem/test/vectors.hpp"

namespace {
class UartSink final : public tandem::test::Sink {
 public:
  void line(const char* text) override { tandem::avrtest::uart_puts(text); }
};
}  // namespace

int main() {
  tandem::avrtest::uart_init();
  UartSink sink;
  const int failures = tandem::test::run_vectors(sink);
  tandem::avrtest::finish(failures == 0);
}
