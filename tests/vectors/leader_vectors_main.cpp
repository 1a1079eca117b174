// The leader-core test vectors on the host: the reference the simavr run must match byte
// for byte (the AVR side is tests/avr/leader_vectors_avr_main.cpp).
#include <cstdio>

#include "leader_vectors.hpp"

namespace {
class StdoutSink final : public tandem::leader_vectors::Sink {
 public:
  void line(const char* text) override { std::printf("%s\r\n", text); }
};
}  // namespace

int main() {
  StdoutSink sink;
  tandem::leader_vectors::run_all(sink);
  std::printf("@@TANDEM-VERDICT PASS\r\n");
  return 0;
}
