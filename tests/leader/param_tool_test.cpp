// tandem param: the generated parameter table in docs/firmware.md, and the parameter
// client against the real leader core (host build) through a loopback and through a pty
// with the serial-port code in between.
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <deque>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "tandem/leader/leader.hpp"
#include "tandem/leader/param_info.hpp"
#include "tandem/leader_tools/param_client.hpp"
#include "tandem/leader_tools/param_doc.hpp"

using namespace tandem;
using namespace tandem::leader;
using namespace tandem::leader_tools;

namespace {

struct Eeprom final : ParamStorage {
  std::vector<uint8_t> mem = std::vector<uint8_t>(1024, 0xFF);
  uint8_t read(uint16_t a) override { return mem.at(a); }
  void write(uint16_t a, uint8_t v) override { mem.at(a) = v; }
};

struct Queue final : FrameSink {
  std::deque<uint8_t> bytes;
  bool send(const uint8_t* b, uint8_t n) override {
    bytes.insert(bytes.end(), b, b + n);
    return true;
  }
};

// The leader core answering at once: write() feeds it, read() returns what it sent.
struct Loopback final : ByteLink {
  Eeprom eeprom;
  Queue out;
  Leader app;
  uint32_t now = 0;
  bool dead = false;  // swallow everything, answer nothing
  Loopback() { app.boot(ResetCause::PowerOn, now, out, eeprom); }
  void write(const uint8_t* d, size_t n) override {
    if (dead) return;
    for (size_t i = 0; i < n; ++i)
      if (app.feed(d[i], now)) app.control_step(now);
  }
  size_t read(uint8_t* buf, size_t cap, int) override {
    size_t n = 0;
    while (n < cap && !out.bytes.empty()) {
      buf[n++] = out.bytes.front();
      out.bytes.pop_front();
    }
    now += 10;
    if (n == 0) app.poll(now);
    return n;
  }
};

}  // namespace

TEST_CASE("docs/firmware.md carries the generated parameter table", "[docs]") {
  std::ifstream in(std::string(TANDEM_SOURCE_DIR) + "/docs/firmware.md");
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  INFO("docs/firmware.md is out of date: run `tandem param doc --write docs/firmware.md`");
  CHECK(extract_param_section(ss.str()) == render_param_table());
}

TEST_CASE("param table: every parameter with its unit, default and range") {
  const std::string t = render_param_table();
  CHECK(t.find("| 1 | `speed_mm_s` | mm/s | 500 | 50 | 2000 |") != std::string::npos);
  for (uint8_t i = 0; i < kParamCount; ++i)
    CHECK(t.find(std::string("`") + param_info(i).name + "`") != std::string::npos);
}

TEST_CASE("param names and indices resolve") {
  CHECK(resolve_param("speed_mm_s") == static_cast<int>(ParamId::SpeedMmS));
  CHECK(resolve_param("1") == 1);
  CHECK(resolve_param("no_such_param") == -1);
  CHECK(resolve_param(std::to_string(kParamCount)) == -1);
  CHECK(resolve_param("") == -1);
}

TEST_CASE("param client: get, range-checked set, save and reset against the leader core") {
  Loopback l;
  ParamClient c(l, 50);
  msg::ParamValue v = c.get(static_cast<uint8_t>(ParamId::SpeedMmS));
  CHECK(v.value == 500);
  CHECK(v.status == msg::ParamStatus::Ok);
  CHECK(same_table(v));
  v = c.set(static_cast<uint8_t>(ParamId::SpeedMmS), 800);
  CHECK(v.status == msg::ParamStatus::Ok);
  CHECK(v.value == 800);
  v = c.set(static_cast<uint8_t>(ParamId::SpeedMmS), 5000);
  CHECK(v.status == msg::ParamStatus::OutOfRange);
  CHECK(v.value == 800);
  CHECK(c.get(200).status == msg::ParamStatus::UnknownIndex);
  CHECK(c.control(msg::MissionAction::SaveParams) == msg::AckStatus::Ok);
  Params stored;
  CHECK(stored.from_image(&l.eeprom.mem[0]));
  CHECK(stored[ParamId::SpeedMmS] == 800);
  CHECK(c.control(msg::MissionAction::ResetParams) == msg::AckStatus::Ok);
  CHECK(c.get(static_cast<uint8_t>(ParamId::SpeedMmS)).value == 500);
}

TEST_CASE("param client: no answer is a clear error after its retries") {
  Loopback l;
  l.dead = true;
  ParamClient c(l, 20, 2);
  CHECK_THROWS_WITH(c.get(0), Catch::Matchers::Contains("no answer from the leader"));
}

TEST_CASE("param client over a serial port (a pty) to the leader core") {
  int master = -1, slave = -1;
  char name[256] = {};
  REQUIRE(openpty(&master, &slave, name, nullptr, nullptr) == 0);
  std::atomic<bool> stop{false};
  // The "firmware": the leader core on the pty's other end, in real time.
  std::thread peer([&] {
    Eeprom eeprom;
    struct FdSink final : FrameSink {
      int fd;
      bool send(const uint8_t* b, uint8_t n) override { return ::write(fd, b, n) == n; }
    } sink;
    sink.fd = master;
    Leader app;
    const auto t0 = std::chrono::steady_clock::now();
    auto now_ms = [&] {
      return static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                       std::chrono::steady_clock::now() - t0)
                                       .count());
    };
    app.boot(ResetCause::PowerOn, now_ms(), sink, eeprom);
    while (!stop) {
      uint8_t buf[64];
      pollfd p{master, POLLIN, 0};
      if (::poll(&p, 1, 5) > 0) {
        const ssize_t n = ::read(master, buf, sizeof buf);
        for (ssize_t i = 0; i < n; ++i)
          if (app.feed(buf[i], now_ms())) app.control_step(now_ms());
      }
      app.poll(now_ms());
    }
  });
  {
    SerialLink link(name, 115200);
    ParamClient c(link, 500);
    CHECK(c.get(static_cast<uint8_t>(ParamId::AltitudeMm)).value == 1000);
    CHECK(c.set(static_cast<uint8_t>(ParamId::AltitudeMm), 1500).value == 1500);
    CHECK(c.get(static_cast<uint8_t>(ParamId::AltitudeMm)).value == 1500);
  }
  stop = true;
  peer.join();
  ::close(slave);
  ::close(master);
}

TEST_CASE("serial link: a missing or unusable port is a clear error") {
  CHECK_THROWS_WITH(
      SerialLink("/nonexistent/ttyUSB9", 115200),
      Catch::Matchers::Contains("cannot open /nonexistent/ttyUSB9: No such file or directory"));
  CHECK_THROWS_WITH(SerialLink("/dev/null", 115200),
                    Catch::Matchers::Contains("/dev/null is not a serial port"));
  CHECK_THROWS_WITH(SerialLink("/dev/null", 1234),
                    Catch::Matchers::Contains("unsupported baud rate 1234"));
}
