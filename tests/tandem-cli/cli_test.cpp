// The `tandem` program as a whole: every verb is listed, usage errors exit 2, and
// `tandem bench` runs the benchmark programs built beside it.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "../support/cli_run.hpp"

namespace {
tandem::test::CliRun tandem_cli(const std::string& args) {
  static const tandem::test::CliSandbox box(TANDEM_BIN, "tandem-cli");
  return box.run(args);
}
}  // namespace

TEST_CASE("tandem --help lists every verb", "[tandem-cli]") {
  const auto r = tandem_cli("--help");
  CHECK(r.status == 0);
  for (const char* verb :
       {"protocol", "avr-run", "drone-sim", "navdump", "send", "monitor", "deploy", "flash",
        "param", "render", "detect", "calibrate-color", "pose", "sim", "bench"}) {
    INFO(verb);
    CHECK(r.out.find(std::string("\n  ") + verb + " ") != std::string::npos);
  }
}

TEST_CASE("usage errors exit 2, from CLI11 and from the verbs alike", "[tandem-cli]") {
  CHECK(tandem_cli("").status == 2);                 // no verb
  CHECK(tandem_cli("no-such-verb").status == 2);     // unknown verb
  CHECK(tandem_cli("pose").status == 2);             // missing FRAME_OR_DIR
  CHECK(tandem_cli("sim").status == 2);              // missing SCENARIO
  CHECK(tandem_cli("render --seed x").status == 2);  // not a number
  const auto r = tandem_cli("render --format XYZW --out /dev/null");
  CHECK(r.status == 2);
  CHECK(r.err.find("unknown format 'XYZW'") != std::string::npos);
}

TEST_CASE("tandem bench runs a built benchmark with its own options", "[tandem-cli]") {
  auto r = tandem_cli("bench --list");
  CHECK(r.status == 0);
  CHECK(r.out.find("pose_accuracy\n") != std::string::npos);
  // Options after the name belong to the program (CLI11 must not reject them).
  r = tandem_cli("bench pose_accuracy --sequences 1 --frames 30");
  CHECK(r.status == 0);
  CHECK(r.out.find("1 sequences x 30 frames") != std::string::npos);
  CHECK(r.out.find("target met") != std::string::npos);
  // The program's failure is the verb's failure.
  r = tandem_cli("bench pose_accuracy --frames 0");
  CHECK(r.status == 1);
  CHECK(r.err.find("pose_accuracy exited with status 2") != std::string::npos);
  r = tandem_cli("bench no_such_bench");
  CHECK(r.status == 2);
  CHECK(r.err.find("no benchmark 'no_such_bench'") != std::string::npos);
  CHECK(r.err.find("pose_accuracy") != std::string::npos);  // names what is built
  r = tandem_cli("bench --bogus");
  CHECK(r.status == 2);
}

TEST_CASE("tandem --version prints the project version", "[tandem-cli]") {
  const auto r = tandem_cli("--version");
  CHECK(r.status == 0);
  CHECK(r.out.rfind(std::string("tandem ") + TANDEM_PROJECT_VERSION, 0) == 0);
  CHECK(r.out.find('\n') == r.out.size() - 1);  // one line
}

#ifdef TANDEM_LEADER_ELF
TEST_CASE("tandem avr-run on the leader firmware prints no raw frames", "[tandem-cli]") {
  // The firmware never gives a verdict: exit 4 after the simulated second.
  const std::string raw = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                          "/tandem-avr-run-" + std::to_string(::getpid()) + ".bin";
  const auto r = tandem_cli("avr-run --max-seconds 1 --uart-out " + raw + " " TANDEM_LEADER_ELF);
  CHECK(r.status == 4);
  for (unsigned char c : r.out) {
    INFO(static_cast<int>(c));
    REQUIRE(((c >= 0x20 && c <= 0x7E) || c == '\n' || c == '\r' || c == '\t'));
  }
  CHECK(r.out.rfind("[frame seq 0] Text severity=Info text=\"boot: ", 0) == 0);
  const std::string bytes = tandem::test::read_text(raw);
  std::remove(raw.c_str());
  CHECK(bytes.find('\0') != std::string::npos);  // the frames were there, raw, in the file
  CHECK(
      tandem_cli("avr-run --frames hex --max-seconds 1 " TANDEM_LEADER_ELF).out.find("[frame, ") !=
      std::string::npos);
}
#endif
