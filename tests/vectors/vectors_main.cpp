// The common-layer test vectors on a hosted target (x86 natively, ARM under qemu-arm).
#include <cstdio>

#include "common_vectors.hpp"

namespace {
class StdoutSink final : public tandem::vectors::Sink {
 public:
  void line(const char* text) override { std::printf("%s\r\n", text); }
};
}  // namespace

int main() {
  StdoutSink sink;
  const int failures = tandem::vectors::run_all(sink);
  std::printf("@@TANDEM-VERDICT %s\r\n", failures == 0 ? "PASS" : "FAIL");
  return failures == 0 ? 0 : 1;
}
