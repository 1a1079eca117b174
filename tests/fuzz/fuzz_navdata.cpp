// libFuzzer target: the navdata parser on arbitrary datagrams (the drone's UDP 5554).
#include <cstddef>
#include <cstdint>

#include "tandem/ardrone/navdata_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  tandem::ardrone::NavdataPacket p;
  (void)tandem::ardrone::parse_navdata(data, size, &p);
  return 0;
}
