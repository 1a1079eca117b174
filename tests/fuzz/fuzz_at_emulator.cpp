// libFuzzer target: the AT decoder and the emulator behind it. The input is split at
// '\n' into datagrams, each followed by 7 ms of simulated time, so REF/PCMD/CONFIG
// values reach the dynamics model and the navdata writer.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tandem/ardrone/at_commands.hpp"
#include "tandem/sim/drone_emulator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  size_t errors = 0;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  (void)tandem::ardrone::parse_at_datagram(all, &errors);
  tandem::sim::DroneEmulator emu;
  const uint8_t wake[4] = {1, 0, 0, 0};
  emu.on_navdata_request(0, wake, 4);
  std::vector<std::vector<uint8_t>> out;
  double t = 0;
  size_t start = 0;
  while (start <= all.size()) {
    size_t nl = all.find('\n', start);
    if (nl == std::string_view::npos) nl = all.size();
    emu.on_at_datagram(t, all.substr(start, nl - start));
    t += 0.007;
    emu.advance(t, &out);
    out.clear();
    start = nl + 1;
  }
  return 0;
}
