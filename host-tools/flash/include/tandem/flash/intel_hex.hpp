// Reading an Intel hex image far enough to know what it writes: the flash bytes it covers
// and the highest address, so `tandem flash` (real run and --dry-run alike) can refuse an
// image that is broken or does not fit the part before avrdude is started.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace tandem::flash {

struct HexExtent {
  uint32_t data_bytes = 0;  // bytes in data records
  uint32_t end = 0;         // one past the highest byte address written
};

// Parses Intel hex text (records 00 data, 01 end of file, 02 extended segment address,
// 03/05 start address, 04 extended linear address; checksums checked). Errors name the
// line: "line 7: bad checksum", "no end-of-file record".
struct HexParse {
  std::optional<HexExtent> extent;
  std::string error;
};
HexParse parse_intel_hex(const std::string& text);

// Flash size in bytes of an avrdude part name (m1284p, atmega1284p, m644p, atmega644p);
// 0 for a part this tool does not know.
uint32_t part_flash_bytes(const std::string& part);

}  // namespace tandem::flash
