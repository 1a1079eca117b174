// tandem drone-sim as a process: a second emulator on ports already in use must fail with
// a clear error instead of sharing them (SO_REUSEADDR let two UDP sockets bind one port,
// and each emulator then got part of the AT commands).
#include <time.h>

#include <catch2/catch.hpp>
#include <sstream>

#include "../support/process.hpp"

using tandem::test::Process;

namespace {
// The ports the first line of a running emulator names ("... navdata N at M ...").
std::pair<std::string, std::string> listening_ports(const Process& sim) {
  std::istringstream in(sim.wait_for_line("listening", 10));
  std::string w, nav, at;
  while (in >> w) {
    if (w == "navdata") in >> nav;
    if (w == "at") in >> at;
  }
  return {nav, at};
}
}  // namespace

TEST_CASE("drone-sim names its time zero on CLOCK_MONOTONIC in its first line",
          "[drone-sim][cli]") {
  tandem::test::TempDir tmp("drone-sim-t0");
  timespec before{}, after{};
  ::clock_gettime(CLOCK_MONOTONIC, &before);
  Process sim({TANDEM_CLI_BIN, "drone-sim", "--navdata-port", "0", "--at-port", "0", "--quiet"},
              tmp.path + "/sim.log");
  std::istringstream in(sim.wait_for_line("listening", 10));
  ::clock_gettime(CLOCK_MONOTONIC, &after);
  std::string w;
  long long t0_us = 0;
  while (in >> w)
    if (w == "monotonic_us") in >> t0_us;
  auto us = [](const timespec& t) { return (long long)t.tv_sec * 1000000 + t.tv_nsec / 1000; };
  CHECK(t0_us >= us(before));  // after its launch, not the launch time itself
  CHECK(t0_us <= us(after));
}

TEST_CASE("a second drone-sim on ports in use fails with exit 2 and names the port",
          "[drone-sim][cli]") {
  tandem::test::TempDir tmp("drone-sim-cli");
  Process first({TANDEM_CLI_BIN, "drone-sim", "--navdata-port", "0", "--at-port", "0", "--quiet"},
                tmp.path + "/first.log");
  const auto [nav, at] = listening_ports(first);
  REQUIRE(!nav.empty());
  REQUIRE(!at.empty());

  std::string out;
  int rc = tandem::test::run_command(
      {TANDEM_CLI_BIN, "drone-sim", "--navdata-port", nav, "--at-port", "0", "--duration", "2"},
      &out, 20);
  CHECK(rc == 2);
  CHECK_THAT(out, Catch::Contains("tandem drone-sim: UDP port " + nav +
                                  " (--navdata-port) is already in use"));
  CHECK_THAT(out, Catch::Contains("(another tandem drone-sim?)"));
  rc = tandem::test::run_command(
      {TANDEM_CLI_BIN, "drone-sim", "--navdata-port", "0", "--at-port", at, "--duration", "2"},
      &out, 20);
  CHECK(rc == 2);
  CHECK_THAT(out, Catch::Contains("UDP port " + at + " (--at-port) is already in use"));
  CHECK(out.find("listening") == std::string::npos);
  CHECK(first.running());  // the first emulator is untouched
}
