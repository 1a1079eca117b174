// AT command encoding (golden values from the reference) and parsing.
#include <catch2/catch.hpp>
#include <string>

#include "tandem/ardrone/at_commands.hpp"

using namespace tandem::ardrone;

TEST_CASE("floats travel as the int32 of their IEEE-754 bits", "[at]") {
  struct Row {
    float value;
    int32_t sent;
  };
  const Row rows[] = {{-0.8f, -1085485875}, {0.75f, 1061158912}, {0.0f, 0},
                      {0.1f, 1036831949},   {0.25f, 1048576000}, {0.5f, 1056964608},
                      {-0.5f, -1090519040}, {1.0f, 1065353216},  {-1.0f, -1082130432}};
  for (const Row& r : rows) {
    CAPTURE(r.value);
    CHECK(at_float(r.value) == r.sent);
    CHECK(at_float_value(r.sent) == r.value);
  }
}

TEST_CASE("AT*REF words always carry the base bits", "[at]") {
  CHECK(ref_bits(false, false) == 290717696u);
  CHECK(ref_bits(true, false) == 290718208u);
  CHECK(ref_bits(false, true) == 290717952u);
  CHECK(kRefBase == 0x11540000u);
}

TEST_CASE("a batch numbers every command and formats it like the SDK", "[at]") {
  uint32_t seq = 1;
  AtBatch b(&seq);
  CHECK(b.ref(ref_bits(true, false)));
  CHECK(b.pcmd(kPcmdProgressive, -0.8f, 0.5f, 0.0f, -1.0f));
  CHECK(b.ftrim());
  CHECK(b.config("general:navdata_demo", "TRUE"));
  CHECK(b.config_ids("00000000", "00000000", "00000000"));
  CHECK(b.comwdg());
  CHECK(b.ctrl(kCtrlAckControl, 0));
  CHECK(b.text() ==
        "AT*REF=1,290718208\r"
        "AT*PCMD=2,1,-1085485875,1056964608,0,-1082130432\r"
        "AT*FTRIM=3\r"
        "AT*CONFIG=4,\"general:navdata_demo\",\"TRUE\"\r"
        "AT*CONFIG_IDS=5,\"00000000\",\"00000000\",\"00000000\"\r"
        "AT*COMWDG=6\r"
        "AT*CTRL=7,5,0\r");
  CHECK(seq == 8);
  CHECK(b.count() == 7);
  // Quotes cannot be smuggled into a CONFIG value.
  CHECK_FALSE(b.config("a:b", "x\"y"));
  CHECK(seq == 8);
}

TEST_CASE("a datagram never exceeds 1024 bytes and refused commands keep their number", "[at]") {
  uint32_t seq = 100;
  AtBatch b(&seq);
  size_t added = 0;
  while (b.pcmd(1, -0.8f, -0.8f, -0.8f, -0.8f))
    ++added;
  CHECK(b.size() <= kAtDatagramMax);
  CHECK(b.size() > kAtDatagramMax - 60);
  CHECK(seq == 100 + added);
}

TEST_CASE("the parser splits datagrams and reads every argument type", "[at]") {
  size_t errors = 0;
  const auto cmds = parse_at_datagram(
      "AT*REF=5,290718208\rAT*PCMD=6,1,-1085485875,0,0,0\rAT*CONFIG=7,\"a:b\",\"x,y\"\r"
      "AT*COMWDG=8\r",
      &errors);
  CHECK(errors == 0);
  REQUIRE(cmds.size() == 4);
  CHECK(cmds[0].name == "REF");
  CHECK(cmds[0].seq == 5);
  CHECK(cmds[0].int_arg(0) == 290718208);
  CHECK(cmds[1].name == "PCMD");
  CHECK(at_float_value(cmds[1].int_arg(1)) == -0.8f);
  CHECK(cmds[2].str_arg(0) == "a:b");
  CHECK(cmds[2].str_arg(1) == "x,y");
  CHECK(cmds[3].name == "COMWDG");
  CHECK(cmds[3].args.empty());
}

TEST_CASE("malformed commands are counted and skipped", "[at]") {
  size_t errors = 0;
  const auto cmds = parse_at_datagram(
      "AT*REF=x,1\rREF=1,2\rAT*PCMD\rAT*CONFIG=3,\"open\rAT*FTRIM=9\rAT*COMWDG=10", &errors);
  REQUIRE(cmds.size() == 1);
  CHECK(cmds[0].name == "FTRIM");
  CHECK(errors == 5);
}
