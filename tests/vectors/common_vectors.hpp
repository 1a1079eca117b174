// Test vectors of the common layer, run identically on x86, under qemu-arm and under
// simavr. Each group prints one line "group <name> n=<count> crc=<crc16 of results>";
// the host test requires the three targets' lines to be byte-identical, which proves
// the fixed-point results bit-exact across 8-, 32- and 64-bit targets. Self-checks
// against known values print "FAIL ..." lines; the last line is the verdict.
#pragma once

#include <stdint.h>

namespace tandem {
namespace vectors {

class Sink {
 public:
  virtual void line(const char* text) = 0;

 protected:
  ~Sink() = default;
};

// Runs every group; returns the number of failed self-checks.
int run_all(Sink& out);

}  // namespace vectors
}  // namespace tandem
