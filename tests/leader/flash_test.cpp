// Flashing: the avrdude command line (what --dry-run and FLASH_DRY_RUN=1 print) and the
// checks that make a missing or unusable port a clear error before avrdude runs.
#include <catch2/catch.hpp>

#include "tandem/flash/avrdude.hpp"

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
