// Complete, defensive navdata parsing (no heap, no I/O): header, every option walked by
// its size, the byte-sum checksum, and the decoded options. Used by the proxy on the
// drone and by `tandem navdump`.
//
// A packet is rejected when the header magic is wrong, an option is shorter than its own
// 4-byte header or runs past the end (so a size-0 option cannot loop), a decoded option
// is shorter than its documented layout, the checksum option is missing, malformed or
// not last, or the checksum (unsigned 32-bit sum of every byte before the checksum
// option) does not match. Unknown tags are skipped by their size.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tandem/ardrone/navdata_options.hpp"
#include "tandem/ardrone/navdata_types.hpp"

namespace tandem::ardrone {

enum class NavdataError : uint8_t {
  None,
  TooShort,          // shorter than header + checksum option
  BadHeader,         // magic is neither 0x55667788 nor 0x55667789
  OptionTruncated,   // fewer than 4 bytes left for an option header
  OptionTooSmall,    // option size < 4 (size 0 would loop forever)
  OptionPastEnd,     // option size runs past the end of the datagram
  OptionBadSize,     // a decoded option is shorter than its documented layout
  TooManyOptions,    // more than kMaxOptions options
  NoChecksum,        // the packet ends without a checksum option
  ChecksumBadSize,   // checksum option size is not 8
  TrailingBytes,     // bytes after the checksum option
  ChecksumMismatch,  // stored checksum differs from the byte sum
};

const char* to_string(NavdataError e);

// Where each option sits in the datagram.
struct OptionRef {
  uint16_t tag = 0;
  uint16_t size = 0;    // including the 4-byte header
  uint32_t offset = 0;  // of the tag field, from the start of the datagram
};

struct NavdataPacket {
  static constexpr size_t kMaxOptions = 64;  // a full 2.x packet has 30

  uint32_t header = 0;
  uint32_t state = 0;
  uint32_t sequence = 0;
  uint32_t vision_defined = 0;

  OptionRef options[kMaxOptions];
  size_t option_count = 0;

  bool has_demo = false;
  DemoOption demo;
  bool has_time = false;
  TimeOption time;
  bool has_raw_measures = false;
  RawMeasures raw_measures;
  bool has_phys_measures = false;
  PhysMeasures phys_measures;
  bool has_gyros_offsets = false;
  GyrosOffsets gyros_offsets;
  bool has_euler_angles = false;
  EulerAngles euler_angles;
  bool has_trims = false;
  Trims trims;
  bool has_altitude = false;
  Altitude altitude;
  bool has_watchdog = false;
  int32_t watchdog = 0;
  bool has_wifi = false;
  uint32_t wifi_link_quality = 0;

  bool has_checksum = false;
  uint32_t checksum_stored = 0;
  uint32_t checksum_computed = 0;  // sum of bytes [0, checksum option offset)
};

// Parses one datagram. On success returns None and fills `out` completely. On failure
// returns the first problem found; `out` then holds whatever was decoded before it
// (header fields, options seen so far, checksums when known) for diagnostics.
NavdataError parse_navdata(const uint8_t* data, size_t len, NavdataPacket* out);

// Unsigned 32-bit sum of `len` bytes: the navdata checksum.
uint32_t navdata_checksum(const uint8_t* data, size_t len);

}  // namespace tandem::ardrone
