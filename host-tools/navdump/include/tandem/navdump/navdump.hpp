// Navdata decoding for `tandem navdump`: datagrams from raw packet files (one or more
// navdata packets back to back, e.g. `nc -u` dumps) and from pcap/pcapng captures
// (libpcap; Ethernet, Linux cooked v1/v2, raw IP and BSD loopback links; IPv4
// fragments reassembled; UDP datagrams from the navdata port), then JSON-lines or CSV
// records of everything tandem::ardrone decodes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tandem/ardrone/navdata_parser.hpp"

namespace tandem::navdump {

struct Datagram {
  std::vector<uint8_t> bytes;
  size_t offset = 0;   // raw files: byte offset in the file
  double time_s = -1;  // captures: capture time stamp (s since the epoch)
  size_t frame = 0;    // captures: 1-based capture frame number (of the last fragment)
};

struct Source {
  std::vector<Datagram> datagrams;
  std::vector<std::string> errors;  // problems of the input itself (truncated capture, ...)
  bool readable = true;             // false: nothing could be read at all
  bool is_capture = false;
  uint64_t reassembly_bytes_copied = 0;  // fragment bytes stored + datagram bytes assembled
};

// Whether the bytes start like a pcap or pcapng file.
bool looks_like_capture(const std::vector<uint8_t>& head);
// Splits a raw file into navdata packets by walking header and options to the checksum
// option. Bytes that do not form a packet are reported (offset and cause) and skipped up
// to the next header magic, so the packets after them are still decoded.
Source split_raw(const std::vector<uint8_t>& bytes);
// Reads a capture file: UDP datagrams sent from `port` (the drone's navdata port).
Source read_capture(const std::string& path, uint16_t port);
// Reads `path`, raw or capture by content. Captures are streamed by libpcap; a raw file
// is read whole, so it is refused beyond `max_bytes` (a directory is refused by name).
constexpr size_t kMaxRawBytes = 256u << 20;
Source read_source(const std::string& path, uint16_t port, size_t max_bytes = kMaxRawBytes);

// Names of the set state bits, in bit order ("flying", "com_watchdog", ...).
std::vector<std::string> state_bit_names(uint32_t state);
const char* state_bit_name(int bit);

// One record per datagram. `error` is None for a good packet.
nlohmann::ordered_json to_json(const std::string& file, size_t index, const Datagram& d,
                               ardrone::NavdataError error, const ardrone::NavdataPacket& p);
std::string csv_header();
std::string to_csv(const std::string& file, size_t index, const Datagram& d,
                   ardrone::NavdataError error, const ardrone::NavdataPacket& p);

}  // namespace tandem::navdump
