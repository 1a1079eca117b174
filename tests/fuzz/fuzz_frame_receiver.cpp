// libFuzzer target: common/'s frame receiver (COBS, CRC, schema lengths) and the
// decoding of every message it accepts, as on any serial link.
#include <cstddef>
#include <cstdint>

#include "tandem/link.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  tandem::Receiver rx;
  auto handler = [](const auto&) {};
  for (size_t i = 0; i < size; ++i)
    (void)rx.push(data[i], handler);
  (void)rx.errors();
  return 0;
}
