// Writes the seed corpora that need encoding (tests/fuzz/corpus/frame_receiver and
// proxy_core): Command/Heartbeat frames from common/'s Sender and navdata packets from
// the emulator. Run once after a schema change: fuzz_make_seeds tests/fuzz/corpus
#include <cstdio>
#include <string>
#include <vector>

#include "tandem/ardrone/at_commands.hpp"
#include "tandem/link.hpp"
#include "tandem/sim/drone_emulator.hpp"

using namespace tandem;
using Bytes = std::vector<uint8_t>;

namespace {
void write(const std::string& path, const Bytes& b) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fwrite(b.data(), 1, b.size(), f);
  std::fclose(f);
}
template <class M>
Bytes encoded(Sender& tx, const M& m) {
  uint8_t buf[frame::kMaxEncoded];
  const uint8_t n = tx.encode(m, buf, sizeof buf);
  return Bytes(buf, buf + n);
}
msg::Command command(msg::CommandMode mode, double pitch = 0) {
  msg::Command c;
  c.mode = mode;
  c.pitch = CmdFraction::from_double(pitch);
  return c;
}
// Navdata the emulator sends: bootstrap packets, then demo ones.
std::vector<Bytes> navdata() {
  sim::DroneEmulator emu;
  const uint8_t wake[4] = {1, 0, 0, 0};
  emu.on_navdata_request(0, wake, 4);
  std::vector<Bytes> out;
  emu.advance(0.1, &out);
  emu.on_at_datagram(0.1, "AT*CONFIG=1,\"general:navdata_demo\",\"TRUE\"\r");
  emu.advance(0.3, &out);
  return out;
}
void record(Bytes& r, uint8_t kind, uint8_t step_ms, const Bytes& b) {
  r.push_back(kind);
  r.push_back(step_ms);
  r.push_back(static_cast<uint8_t>(b.size() > 255 ? 255 : b.size()));
  r.insert(r.end(), b.begin(), b.begin() + static_cast<long>(b.size() > 255 ? 255 : b.size()));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds CORPUS_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  Sender tx;
  msg::Heartbeat hb;
  hb.protocol_version = msg::kProtocolVersion;
  Bytes link;
  for (const auto& c : {command(msg::CommandMode::FlatTrim), command(msg::CommandMode::TakeOff),
                        command(msg::CommandMode::Move, -0.5), command(msg::CommandMode::Land)}) {
    const Bytes f = encoded(tx, c);
    link.insert(link.end(), f.begin(), f.end());
  }
  const Bytes h = encoded(tx, hb);
  link.insert(link.end(), h.begin(), h.end());
  write(dir + "/frame_receiver/commands.bin", link);
  Bytes noisy = link;
  noisy.insert(noisy.begin() + 5, {0x00, 0x13, 0x37});
  write(dir + "/frame_receiver/noisy.bin", noisy);

  const std::vector<Bytes> nav = navdata();
  Bytes flight;
  for (size_t i = 0; i < nav.size(); ++i) {
    record(flight, 1, 67, nav[i]);
    record(flight, 0, 20,
           encoded(tx, command(i < 2   ? msg::CommandMode::Hover
                               : i < 4 ? msg::CommandMode::TakeOff
                                       : msg::CommandMode::Move,
                               -0.3)));
  }
  record(flight, 0, 250, Bytes{});  // silence: the failsafes
  record(flight, 0, 250, Bytes{});
  write(dir + "/proxy_core/flight.bin", flight);
  std::printf("seeds written to %s (%zu navdata packets)\n", dir.c_str(), nav.size());
  return 0;
}
