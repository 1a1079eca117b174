// The leader-core test vectors on the host (the reference) or on the AVR (UART0).
#include "leader_vectors.hpp"

#if defined(__AVR__)
#include "../../tests/avr/avr_test_io.hpp"
#else
#include <cstdio>
#endif

namespace {
class Out final : public tandem::leader_vectors::Sink {
 public:
  void line(const char* text) override {
#if defined(__AVR__)
    tandem::avrtest::uart_puts(text);
#else
    std::printf("%s\r\n", text);
#endif
  }
};
}  // namespace

int main() {
#if defined(__AVR__)
  tandem::avrtest::uart_init();
#endif
  Out out;
  tandem::leader_vectors::run_all(out);
#if defined(__AVR__)
  tandem::avrtest::finish(true);
#else
  std::printf("@@TANDEM-VERDICT PASS\r\n");
  return 0;
#endif
}
