// A vector suite (common_vectors.cpp or leader_vectors.cpp, whichever is linked) on a
// hosted target: x86 natively, ARM under qemu-arm. The AVR side is tests/avr/vectors_avr_main.cpp.
#include <cstdio>

#include "tandem/test/vectors.hpp"

namespace {
class StdoutSink final : public tandem::test::Sink {
 public:
  void line(const char* text) override { std::printf("%s\r\n", text); }
};
}  // namespace

int main() {
  StdoutSink sink;
  const int failures = tandem::test::run_vectors(sink);
  std::printf("@@TANDEM-VERDICT %s\r\n", failures == 0 ? "PASS" : "FAIL");
  return failures == 0 ? 0 : 1;
}
