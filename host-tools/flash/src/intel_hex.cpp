#include "tandem/flash/intel_hex.hpp"

#include <sstream>
#include <vector>

namespace tandem::flash {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// The record's bytes (count, address, type, data, checksum), or an error.
std::optional<std::vector<uint8_t>> record_bytes(const std::string& line, std::string* why) {
  if (line.size() < 11 || line[0] != ':' || line.size() % 2 == 0) {
    *why = "not an Intel hex record";
    return std::nullopt;
  }
  std::vector<uint8_t> b;
  for (size_t i = 1; i + 1 < line.size(); i += 2) {
    const int hi = hex_digit(line[i]), lo = hex_digit(line[i + 1]);
    if (hi < 0 || lo < 0) {
      *why = "not a hex digit";
      return std::nullopt;
    }
    b.push_back(static_cast<uint8_t>(hi << 4 | lo));
  }
  if (b.size() != 5u + b[0]) {
    *why = "length does not match its byte count";
    return std::nullopt;
  }
  uint8_t sum = 0;
  for (uint8_t v : b)
    sum = static_cast<uint8_t>(sum + v);
  if (sum != 0) {
    *why = "bad checksum";
    return std::nullopt;
  }
  return b;
}

}  // namespace

HexParse parse_intel_hex(const std::string& text) {
  HexParse r;
  HexExtent e;
  uint32_t base = 0;  // from type 02 (segment << 4) or 04 (linear << 16) records
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::string why;
    const auto b = record_bytes(line, &why);
    if (!b) {
      r.error = "line " + std::to_string(n) + ": " + why;
      return r;
    }
    const uint32_t count = (*b)[0], address = static_cast<uint32_t>((*b)[1] << 8 | (*b)[2]);
    const uint8_t type = (*b)[3];
    const uint32_t value = count == 2 ? static_cast<uint32_t>((*b)[4] << 8 | (*b)[5]) : 0;
    if (type == 0x00) {
      e.data_bytes += count;
      if (count > 0 && base + address + count > e.end) e.end = base + address + count;
    } else if (type == 0x01) {
      r.extent = e;
      return r;
    } else if (type == 0x02 || type == 0x04) {
      if (count != 2) {
        r.error = "line " + std::to_string(n) + ": address record without 2 data bytes";
        return r;
      }
      base = type == 0x02 ? value << 4 : value << 16;
    } else if (type != 0x03 && type != 0x05) {
      r.error = "line " + std::to_string(n) + ": unknown record type " + std::to_string(type);
      return r;
    }
  }
  r.error = "no end-of-file record (truncated?)";
  return r;
}

uint32_t part_flash_bytes(const std::string& part) {
  if (part == "m1284p" || part == "atmega1284p" || part == "m1284" || part == "atmega1284")
    return 128u * 1024;
  if (part == "m644p" || part == "atmega644p" || part == "m644" || part == "atmega644")
    return 64u * 1024;
  return 0;
}

}  // namespace tandem::flash
