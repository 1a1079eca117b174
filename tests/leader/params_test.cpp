// Parameters: compiled defaults within range, range-checked writes, the EEPROM image
// (layout version + table CRC + CRC-16; anything invalid loads the defaults), and the
// table's identity.
#include <catch2/catch.hpp>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "tandem/crc16.hpp"
#include "tandem/leader/param_info.hpp"
#include "tandem/leader/params.hpp"

using namespace tandem;
using namespace tandem::leader;

TEST_CASE("parameter table: defaults in range, units in the names, unique", "[params]") {
  Params p;
  std::set<std::string> names;
  for (uint8_t i = 0; i < kParamCount; ++i) {
    const ParamInfo& info = param_info(i);
    CAPTURE(info.name);
    CHECK(info.min <= info.default_value);
    CHECK(info.default_value <= info.max);
    CHECK(p.get(i) == info.default_value);
    CHECK(Params::min(i) == info.min);
    CHECK(Params::max(i) == info.max);
    CHECK(names.insert(info.name).second);
    CHECK(find_param(info.name) == i);
    // A unit suffix in the name unless it is a pure number or an enum.
    const std::string n = info.name, u = info.unit;
    if (u != "1" && u != "enum") {
      const bool suffixed =
          n.find("_mm") != std::string::npos || n.find("_ms") != std::string::npos ||
          n.find("_s") != std::string::npos || n.find("_pct") != std::string::npos ||
          n.find("_mrad") != std::string::npos;
      CHECK(suffixed);
    }
  }
  CHECK(find_param("no_such_parameter") == -1);
}

TEST_CASE("parameter writes are range-checked", "[params]") {
  Params p;
  const uint8_t speed = static_cast<uint8_t>(ParamId::SpeedMmS);
  CHECK(p.set(speed, 800) == msg::ParamStatus::Ok);
  CHECK(p[ParamId::SpeedMmS] == 800);
  CHECK(p.set(speed, Params::max(speed) + 1) == msg::ParamStatus::OutOfRange);
  CHECK(p.set(speed, Params::min(speed) - 1) == msg::ParamStatus::OutOfRange);
  CHECK(p.set(speed, 100000) == msg::ParamStatus::OutOfRange);  // beyond int16 too
  CHECK(p[ParamId::SpeedMmS] == 800);                           // unchanged
  CHECK(p.set(kParamCount, 1) == msg::ParamStatus::UnknownIndex);
  CHECK(p.get(kParamCount) == 0);
}

TEST_CASE("EEPROM image: round trip, layout, and invalid images give the defaults",
          "[params][eeprom]") {
  Params p;
  p.set(static_cast<uint8_t>(ParamId::Shape), 2);
  p.set(static_cast<uint8_t>(ParamId::AltitudeMm), -1);  // out of range: refused
  p.set(static_cast<uint8_t>(ParamId::AltitudeMm), 1500);
  std::vector<uint8_t> image(kParamImageSize);
  p.to_image(image.data());
  // Layout: version, count, table CRC (LE), int16 values (LE), CRC-16 (LE) of the rest.
  CHECK(image[0] == kParamLayoutVersion);
  CHECK(image[1] == kParamCount);
  CHECK((image[2] | image[3] << 8) == kParamTableCrc);
  const size_t alt = 4 + 2 * static_cast<size_t>(ParamId::AltitudeMm);
  CHECK((image[alt] | image[alt + 1] << 8) == 1500);
  CHECK((image[kParamImageSize - 2] | image[kParamImageSize - 1] << 8) ==
        crc16(image.data(), kParamImageSize - 2));

  Params q;
  REQUIRE(q.from_image(image.data()));
  for (uint8_t i = 0; i < kParamCount; ++i)
    CHECK(q.get(i) == p.get(i));

  // Any single corrupted bit anywhere: refused, and the defaults are in force.
  const Params defaults;
  for (size_t byte = 0; byte < image.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> bad = image;
      bad[byte] ^= static_cast<uint8_t>(1 << bit);
      Params r = p;
      CAPTURE(byte, bit);
      CHECK_FALSE(r.from_image(bad.data()));
      CHECK(r.get(static_cast<uint8_t>(ParamId::AltitudeMm)) ==
            defaults.get(static_cast<uint8_t>(ParamId::AltitudeMm)));
    }
  }
  // Erased EEPROM (all 0xFF) and a zeroed one.
  std::vector<uint8_t> erased(kParamImageSize, 0xFF), zero(kParamImageSize, 0);
  Params r;
  CHECK_FALSE(r.from_image(erased.data()));
  CHECK_FALSE(r.from_image(zero.data()));
  // A correctly checksummed image with an out-of-range value is refused too.
  std::vector<uint8_t> sneaky = image;
  sneaky[alt] = 0x10;
  sneaky[alt + 1] = 0x27;  // 10000 mm, above the range
  const uint16_t crc = crc16(sneaky.data(), kParamImageSize - 2);
  sneaky[kParamImageSize - 2] = static_cast<uint8_t>(crc & 0xFF);
  sneaky[kParamImageSize - 1] = static_cast<uint8_t>(crc >> 8);
  CHECK_FALSE(r.from_image(sneaky.data()));
  CHECK(r.get(static_cast<uint8_t>(ParamId::AltitudeMm)) ==
        defaults.get(static_cast<uint8_t>(ParamId::AltitudeMm)));
}

TEST_CASE("the parameter table CRC changes with the table", "[params]") {
  // kParamTableCrc is computed at compile time over names, units and ranges; a stored
  // image from a different table is refused by it. Recompute it here independently.
  uint16_t c = kCrc16Init;
  auto text = [&](const char* s) {
    c = crc16(reinterpret_cast<const uint8_t*>(s), std::strlen(s) + 1, c);
  };
  auto i16 = [&](int16_t v) {
    const uint8_t b[2] = {static_cast<uint8_t>(v & 0xFF), static_cast<uint8_t>((v >> 8) & 0xFF)};
    c = crc16(b, 2, c);
  };
  for (uint8_t i = 0; i < kParamCount; ++i) {
    const ParamInfo& info = param_info(i);
    text(info.name);
    text(info.unit);
    i16(info.min);
    i16(info.max);
    i16(info.default_value);
  }
  CHECK(c == kParamTableCrc);
}
