// Test vectors of the leader core, run natively and under simavr: each group prints
// "group <name> n=<count> crc=<crc16 of the results>"; a host test requires the AVR's
// lines to equal the native ones byte for byte. That proves the core's integer maths
// (16-bit int, 32-bit double on the AVR) gives exactly the results the host unit tests
// checked, for every figure, the odometry, the controller, the mission, the parameter
// image and the whole application's output bytes.
#pragma once

#include <stdint.h>

namespace tandem {
namespace leader_vectors {

class Sink {
 public:
  virtual void line(const char* text) = 0;

 protected:
  ~Sink() = default;
};

void run_all(Sink& out);

}  // namespace leader_vectors
}  // namespace tandem
