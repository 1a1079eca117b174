// libFuzzer target: the whole proxy core fed serial bytes and navdata datagrams in
// simulated time. Input: records of [kind, time step ms, length, bytes...]; kind bit 0
// picks navdata (1) or serial (0).
#include <cstddef>
#include <cstdint>
#include <string>

#include "tandem/proxy/proxy_core.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  tandem::proxy::ProxyCore core({}, 0);
  uint64_t t_us = 0;
  size_t i = 0;
  while (i + 3 <= size) {
    const uint8_t kind = data[i], step_ms = data[i + 1];
    size_t len = data[i + 2];
    i += 3;
    if (len > size - i) len = size - i;
    t_us += static_cast<uint64_t>(step_ms) * 1000;
    if (kind & 1)
      core.on_navdata_datagram(t_us, data + i, len);
    else
      core.on_serial_bytes(t_us, data + i, len);
    i += len;
    core.tick(t_us);
    std::string at;
    while (core.take_at_datagram(&at)) {
    }
    (void)core.take_wake_request();
    size_t n = 0;
    while (core.serial_out().peek(&n))
      core.serial_out().consume(n, nullptr);
    (void)core.take_log();
  }
  return 0;
}
