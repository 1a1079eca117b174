// Flashing: the avrdude command line (what --dry-run and FLASH_DRY_RUN=1 print) and the
// checks that make a missing or unusable port a clear error before avrdude runs.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "../support/process.hpp"
#include "tandem/flash/avrdude.hpp"
#include "tandem/flash/intel_hex.hpp"

using namespace tandem::flash;
using Catch::Matchers::Contains;

TEST_CASE("flash: the default command writes leader.hex through a serial bootloader") {
  const FlashOptions o;
  CHECK(shell_line(avrdude_command(o)) ==
        "avrdude -p m1284p -c arduino -P /dev/ttyUSB0 -b 115200 -U "
        "flash:w:build/avr/bin/leader.hex:i");
}

TEST_CASE("flash: programmer, port, part, baud and image are passed through") {
  FlashOptions o;
  o.programmer = "stk500v2";
  o.port = "/dev/ttyACM1";
  o.part = "m644p";
  o.baud = 57600;
  o.hex = "out/fw.hex";
  o.verify = false;
  CHECK(avrdude_command(o) == std::vector<std::string>{"avrdude", "-p", "m644p", "-c", "stk500v2",
                                                       "-P", "/dev/ttyACM1", "-b", "57600", "-V",
                                                       "-U", "flash:w:out/fw.hex:i"});
}

TEST_CASE("flash: USB programmers get -P usb and no baud rate") {
  FlashOptions o;
  o.programmer = "usbasp";
  CHECK(shell_line(avrdude_command(o)) ==
        "avrdude -p m1284p -c usbasp -P usb -U flash:w:build/avr/bin/leader.hex:i");
  CHECK_FALSE(check_port(o).has_value());  // nothing to check: avrdude finds the device
  o.baud = 0;
  o.programmer = "arduino";
  o.port = "/dev/ttyUSB3";
  CHECK(shell_line(avrdude_command(o)) ==
        "avrdude -p m1284p -c arduino -P /dev/ttyUSB3 -U flash:w:build/avr/bin/leader.hex:i");
}

TEST_CASE("flash: the printed command quotes what a shell would split") {
  CHECK(shell_line({"avrdude", "-U", "flash:w:my fw's.hex:i"}) ==
        "avrdude -U 'flash:w:my fw'\\''s.hex:i'");
  CHECK(shell_line({"a", ""}) == "a ''");
}

TEST_CASE("flash: a missing port is a clear error") {
  FlashOptions o;
  o.port = "/nonexistent/ttyUSB9";
  const auto why = check_port(o);
  REQUIRE(why.has_value());
  CHECK_THAT(*why, Contains("serial port /nonexistent/ttyUSB9 does not exist"));
}

TEST_CASE("flash: a port that cannot be opened, or is no serial device, is a clear error") {
  FlashOptions o;
  o.port = "/";  // a directory: open() fails even as root
  auto why = check_port(o);
  REQUIRE(why.has_value());
  CHECK_THAT(*why, Contains("cannot open serial port /:"));
  o.port = "/dev/null";  // opens, but is no terminal (avrdude: "cannot set attributes")
  why = check_port(o);
  REQUIRE(why.has_value());
  CHECK_THAT(*why, Contains("/dev/null is not a serial port"));
  o.programmer.clear();
  why = check_port(o);
  REQUIRE(why.has_value());
  CHECK_THAT(*why, Contains("no programmer"));
}

TEST_CASE("flash: a missing image is a clear error") {
  FlashOptions o;
  o.hex = "/nonexistent/leader.hex";
  const auto why = check_hex(o);
  REQUIRE(why.has_value());
  CHECK_THAT(*why, Contains("/nonexistent/leader.hex not found"));
}

TEST_CASE("flash: a program that cannot be started is reported, not thrown") {
  std::string error;
  CHECK(run({"/nonexistent/avrdude", "-?"}, &error) == -1);
  CHECK_THAT(error, Contains("cannot run /nonexistent/avrdude"));
  CHECK(run({"true"}, &error) == 0);
  CHECK(run({"false"}, &error) == 1);
}

namespace {
// One Intel hex record with its checksum.
std::string record(uint8_t type, uint16_t address, const std::vector<uint8_t>& data) {
  std::vector<uint8_t> b = {static_cast<uint8_t>(data.size()), static_cast<uint8_t>(address >> 8),
                            static_cast<uint8_t>(address & 0xFF), type};
  b.insert(b.end(), data.begin(), data.end());
  uint8_t sum = 0;
  for (uint8_t v : b)
    sum = static_cast<uint8_t>(sum + v);
  b.push_back(static_cast<uint8_t>(-sum));
  std::string line = ":";
  char hex[3];
  for (uint8_t v : b) {
    std::snprintf(hex, sizeof hex, "%02X", v);
    line += hex;
  }
  return line + "\n";
}
}  // namespace

TEST_CASE("flash: Intel hex extent with extended addresses, damage named by line") {
  const std::string data = record(0, 0x0100, std::vector<uint8_t>(16, 0xAA));
  auto r = parse_intel_hex(data + record(4, 0, {0x00, 0x01}) + record(0, 0x0010, {1, 2}) +
                           record(1, 0, {}));
  REQUIRE(r.extent.has_value());
  CHECK(r.extent->data_bytes == 18);
  CHECK(r.extent->end == 0x10012);
  r = parse_intel_hex(record(2, 0, {0x10, 0x00}) + record(0, 0x0004, {1}) + record(1, 0, {}));
  REQUIRE(r.extent.has_value());
  CHECK(r.extent->end == 0x10005);  // segment 0x1000 << 4
  std::string bad = data;
  bad[9] = bad[9] == '0' ? '1' : '0';
  CHECK(parse_intel_hex(bad + record(1, 0, {})).error == "line 1: bad checksum");
  CHECK(parse_intel_hex(data).error == "no end-of-file record (truncated?)");
  CHECK(parse_intel_hex(data + "hello\n").error == "line 2: not an Intel hex record");
  CHECK(parse_intel_hex(data + ":0G\n").error == "line 2: not an Intel hex record");
}

TEST_CASE("flash: an image must fit the part, below a serial bootloader's boot section") {
  tandem::test::TempDir tmp("flash-fit");
  FlashOptions o;
  o.hex = tmp.path + "/fw.hex";
  auto write = [&](uint32_t end) {  // 4 bytes ending at `end`
    const uint32_t at = end - 4;
    std::ofstream out(o.hex);
    out << record(4, 0, {static_cast<uint8_t>(at >> 24), static_cast<uint8_t>(at >> 16)})
        << record(0, static_cast<uint16_t>(at & 0xFFFF), {1, 2, 3, 4}) << record(1, 0, {});
  };
  CHECK(writable_flash_bytes(o) == 131072 - 1024);  // arduino: the bootloader stays
  write(131072 - 1024);
  CHECK_FALSE(check_hex(o).has_value());
  write(131072);
  auto why = check_hex(o);
  REQUIRE(why.has_value());
  CHECK_THAT(*why, Contains("does not fit: it ends at byte 131072, the m1284p has 130048 bytes of "
                            "flash below its 1 KiB bootloader"));
  o.programmer = "usbasp";  // ISP: the whole flash
  CHECK_FALSE(check_hex(o).has_value());
  o.part = "m644p";
  write(65536 + 4);
  CHECK_THAT(check_hex(o).value_or(""), Contains("the m644p has 65536 bytes of flash"));
  o.part = "t85";
  CHECK_THAT(check_hex(o).value_or(""), Contains("unknown part 't85'"));
  std::ofstream(o.hex) << record(1, 0, {});
  o.part = "m1284p";
  CHECK_THAT(check_hex(o).value_or(""), Contains("holds no data"));
}
