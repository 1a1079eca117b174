// libFuzzer target: navdump's inputs: pcap/pcapng through libpcap and our link-layer,
// IPv4 and fragment handling, or raw navdata split into packets, then every record
// formatted as JSON and CSV.
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "fuzz_file.hpp"
#include "tandem/navdump/navdump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace nd = tandem::navdump;
  const std::string path = tandem::fuzz::input_file(data, size, "cap");
  const nd::Source s = nd::read_source(path, 5554, 1u << 20);
  size_t i = 0;
  for (const nd::Datagram& d : s.datagrams) {
    tandem::ardrone::NavdataPacket p;
    const auto err = tandem::ardrone::parse_navdata(d.bytes.data(), d.bytes.size(), &p);
    (void)nd::to_json("fuzz", i, d, err, p).dump();
    (void)nd::to_csv("fuzz", i, d, err, p);
    ++i;
  }
  std::remove(path.c_str());
  return 0;
}
