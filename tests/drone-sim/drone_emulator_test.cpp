// The AR.Drone emulator core in simulated time: navdata bootstrap/demo/full, the AT
// sequence rule, REF/PCMD/FTRIM/CONFIG(_IDS)/CTRL/COMWDG semantics, watchdogs, the
// 2.0 multiconfig rule, determinism.
#include <catch2/catch.hpp>
#include <string>

#include "tandem/ardrone/at_commands.hpp"
#include "tandem/ardrone/navdata_parser.hpp"
#include "tandem/sim/drone_emulator.hpp"

using namespace tandem;
using sim::DroneEmulator;
namespace st = ardrone::state;

namespace {
struct Bench {
  explicit Bench(sim::EmulatorConfig c = {}) : emu(c) {}
  DroneEmulator emu;
  double t = 0;
  uint32_t seq = 1;
  std::vector<std::vector<uint8_t>> packets;
  // Runs for `s` seconds; with `keepalive`, sends the current REF+PCMD every 30 ms.
  void run(double s, bool keepalive = true) {
    const double end = t + s;
    while (t < end - 1e-9) {
      t += 0.001;
      emu.advance(t, &packets);
      if (keepalive && std::fmod(t + 1e-9, 0.030) < 0.001) at_ref_pcmd();
    }
  }
  void at(const std::string& datagram) { emu.on_at_datagram(t, datagram); }
  void at_ref_pcmd() {
    ardrone::AtBatch b(&seq);
    b.ref(ardrone::ref_bits(takeoff, emergency));
    b.pcmd(flag, roll, pitch, gaz, yaw);
    at(b.text());
  }
  void wake() {
    const uint8_t w[4] = {1, 0, 0, 0};
    emu.on_navdata_request(t, w, 4);
  }
  void config(const std::string& k, const std::string& v, bool ids = false) {
    ardrone::AtBatch b(&seq);
    if (ids) b.config_ids("00000000", "00000000", "00000000");
    b.config(k, v);
    at(b.text());
  }
  void ctrl5() {
    ardrone::AtBatch b(&seq);
    b.ctrl(ardrone::kCtrlAckControl, 0);
    at(b.text());
  }
  ardrone::NavdataPacket last() {
    REQUIRE(!packets.empty());
    ardrone::NavdataPacket p;
    REQUIRE(ardrone::parse_navdata(packets.back().data(), packets.back().size(), &p) ==
            ardrone::NavdataError::None);
    return p;
  }
  bool takeoff = false, emergency = false;
  int flag = 0;
  float roll = 0, pitch = 0, gaz = 0, yaw = 0;
};
}  // namespace

TEST_CASE("navdata starts at the wake-up, in bootstrap mode, at 15 Hz", "[drone-sim]") {
  Bench b;
  b.run(0.5);
  CHECK(b.packets.empty());
  b.wake();
  b.run(1.0);
  CHECK(b.packets.size() == Approx(15).margin(1));
  const auto p = b.last();
  CHECK((p.state & st::kNavdataBootstrap) != 0);
  CHECK(p.option_count == 1);  // checksum only
  CHECK(b.packets.back().size() == 24);
}

TEST_CASE("navdata_demo TRUE: ACK, CTRL clears it, demo options at 15 Hz", "[drone-sim]") {
  Bench b;
  b.wake();
  b.run(0.2);
  b.config("general:navdata_demo", "TRUE");
  b.run(0.2);
  auto p = b.last();
  CHECK((p.state & st::kCommandAck) != 0);
  CHECK((p.state & st::kNavdataDemo) != 0);
  CHECK((p.state & st::kNavdataBootstrap) == 0);
  b.ctrl5();
  b.run(0.2);
  p = b.last();
  CHECK((p.state & st::kCommandAck) == 0);
  // Default navdata_options: demo + vision_detect.
  REQUIRE(p.option_count == 3);
  CHECK(p.options[0].tag == 0);
  CHECK(p.options[1].tag == 16);
  CHECK(p.options[1].size == 328);
  b.config("general:navdata_options", "3");
  b.packets.clear();
  b.run(1.0);
  p = b.last();
  CHECK(p.has_demo);
  CHECK(p.has_time);
  CHECK(p.option_count == 3);
  CHECK(b.packets.size() == Approx(15).margin(1));
}

TEST_CASE("navdata_demo FALSE: every modelled option at 200 Hz, valid checksums", "[drone-sim]") {
  Bench b;
  b.wake();
  b.run(0.1);
  b.config("general:navdata_demo", "FALSE");
  b.run(0.1);
  b.packets.clear();
  b.run(1.0);
  CHECK(b.packets.size() == Approx(200).margin(2));
  for (const auto& d : b.packets) {
    ardrone::NavdataPacket p;
    REQUIRE(ardrone::parse_navdata(d.data(), d.size(), &p) == ardrone::NavdataError::None);
  }
  const auto p = b.last();
  CHECK((p.state & st::kNavdataDemo) == 0);
  CHECK(p.has_demo);
  CHECK(p.has_time);
  CHECK(p.has_raw_measures);
  CHECK(p.has_phys_measures);
  CHECK(p.has_euler_angles);
  CHECK(p.has_altitude);
  CHECK(p.raw_measures.vbat_raw_mv > 12000);                        // full battery
  CHECK(p.phys_measures.phys_accs[2] == Approx(-1000).margin(20));  // level: 1 g down
}

TEST_CASE("AT sequence numbers: increasing only, 1 resets", "[drone-sim]") {
  Bench b;
  b.at("AT*REF=5,290718208\r");
  CHECK(b.emu.stats().commands == 1);
  b.at("AT*REF=5,290717696\rAT*REF=3,290717696\r");
  CHECK(b.emu.stats().seq_rejected == 2);
  b.at("AT*REF=1,290717696\rAT*REF=2,290717696\r");
  CHECK(b.emu.stats().commands == 3);
  b.at("AT*REF=x\rAT*FOO=9\r");
  CHECK(b.emu.stats().malformed == 1);
  CHECK(b.emu.stats().unknown == 1);
}

TEST_CASE("REF/PCMD fly the model: take-off, forward, hover, land", "[drone-sim]") {
  Bench b;
  b.wake();
  b.config("general:navdata_demo", "TRUE");
  b.at("AT*FTRIM=" + std::to_string(b.seq++) + "\r");
  CHECK(b.emu.model().trimmed());
  b.takeoff = true;
  b.run(4);
  CHECK(b.emu.model().truth().phase == sim::FlightPhase::Flying);
  CHECK((b.last().state & st::kFlying) != 0);
  b.flag = 1;
  b.pitch = -1;
  b.run(3);
  CHECK(b.emu.model().truth().vx_m_s > 2);
  CHECK(b.last().demo.vx_mm_s > 2000);
  b.flag = 0;  // values ignored: hover
  b.run(6);
  CHECK(std::abs(b.emu.model().truth().vx_m_s) < 0.05);
  b.takeoff = false;
  b.run(4);
  CHECK(b.emu.model().truth().phase == sim::FlightPhase::Landed);
  CHECK((b.last().state & st::kFlying) == 0);
}

TEST_CASE("watchdogs: 50 ms sets bit 30, 2 s is com lost: land, stop navdata", "[drone-sim]") {
  Bench b;
  b.wake();
  b.config("general:navdata_demo", "TRUE");
  b.takeoff = true;
  b.run(4);
  REQUIRE(b.emu.model().truth().phase == sim::FlightPhase::Flying);
  CHECK((b.last().state & st::kComWatchdog) == 0);
  b.run(0.2, false);
  CHECK((b.last().state & st::kComWatchdog) != 0);
  b.at("AT*COMWDG=" + std::to_string(b.seq++) + "\r");
  b.run(0.04, false);
  CHECK((b.last().state & st::kComWatchdog) == 0);
  b.run(2.1, false);
  CHECK((b.last().state & st::kComLost) != 0);
  CHECK_FALSE(b.emu.streaming());
  const size_t n = b.packets.size();
  b.run(1.0, false);
  CHECK(b.packets.size() == n);  // silent until the next wake-up
  CHECK(b.emu.model().truth().phase != sim::FlightPhase::Flying);
  b.wake();
  b.run(0.2);
  CHECK(b.packets.size() > n);
  CHECK((b.last().state & st::kComLost) == 0);
}

TEST_CASE("a 2.0 ignores user-category CONFIG without CONFIG_IDS but a 1.0 does not",
          "[drone-sim]") {
  for (int version : {2, 1}) {
    sim::EmulatorConfig c;
    c.drone_version = version;
    Bench b(c);
    b.config("control:altitude_max", "1500");
    CAPTURE(version);
    CHECK(b.emu.stats().config_ignored == (version == 2 ? 1u : 0u));
    CHECK(b.emu.model().config().altitude_max_m == (version == 2 ? 3.0 : 1.5));
    b.config("control:altitude_max", "1500", true);
    CHECK(b.emu.model().config().altitude_max_m == 1.5);
    b.config("control:euler_angle_max", "0.1", true);
    CHECK(b.emu.model().config().euler_angle_max_rad == 0.1);
    CHECK(*b.emu.config_value("control:euler_angle_max") == "0.1");
  }
}

TEST_CASE("emergency bit 8 cuts the motors and state bit 31 shows it", "[drone-sim]") {
  Bench b;
  b.wake();
  b.config("general:navdata_demo", "TRUE");
  b.takeoff = true;
  b.run(4);
  b.emergency = true;
  b.run(0.5);
  CHECK(b.emu.model().truth().phase == sim::FlightPhase::Emergency);
  CHECK((b.last().state & st::kEmergency) != 0);
}

TEST_CASE("same seed, same navdata bytes", "[drone-sim]") {
  auto run = [](uint64_t seed) {
    sim::EmulatorConfig c;
    c.seed = seed;
    Bench b(c);
    b.wake();
    b.config("general:navdata_demo", "FALSE");
    b.takeoff = true;
    b.run(3);
    return b.packets;
  };
  CHECK(run(5) == run(5));
  CHECK(run(5) != run(6));
}

// The developer guide describes REF bit 9 as a level ("take off / stay flying" while 1,
// land while 0, repeated until the navdata shows the change); the emulator reads it so
// and takes a landed drone up whenever it sees the bit. This is the worst case the proxy
// guards against (docs/reliability.md): here it is shown for a com-lost landing, an
// emergency reset on the ground and a drone that has just powered on.
TEST_CASE("a held REF take-off bit takes a landed drone up again", "[drone-sim][safety]") {
  Bench b;
  b.wake();
  b.config("general:navdata_demo", "TRUE");
  b.takeoff = true;
  b.run(4);
  REQUIRE(b.emu.model().truth().phase == sim::FlightPhase::Flying);
  b.run(2.1, false);  // com lost: the drone lands by itself
  b.run(5, false);
  REQUIRE(b.emu.model().truth().phase == sim::FlightPhase::Landed);
  b.run(4);  // the client comes back still holding the bit
  CHECK(b.emu.model().truth().phase == sim::FlightPhase::Flying);

  b.emergency = true;  // emergency: motors off, it falls
  b.run(3);
  b.emergency = false;
  b.run(0.1);
  b.emergency = true;  // reset on the ground, bit 9 still held
  b.run(0.1);
  b.emergency = false;
  b.run(4);
  CHECK(b.emu.model().truth().phase == sim::FlightPhase::Flying);

  Bench fresh;  // power-on: the first REF it hears carries bit 9
  fresh.takeoff = true;
  fresh.run(4);
  CHECK(fresh.emu.model().truth().phase == sim::FlightPhase::Flying);
}

TEST_CASE("a flying drone keeps flying on PCMD and COMWDG alone, without REF",
          "[drone-sim][safety]") {
  Bench b;
  b.wake();
  b.config("general:navdata_demo", "TRUE");
  b.takeoff = true;
  b.run(4);
  REQUIRE(b.emu.model().truth().phase == sim::FlightPhase::Flying);
  for (int i = 0; i < 100; ++i) {  // 3 s of what the proxy sends while navdata is stale
    ardrone::AtBatch a(&b.seq);
    a.pcmd(0, 0, 0, 0, 0);
    b.at(a.text());
    b.run(0.03, false);
  }
  CHECK(b.emu.model().truth().phase == sim::FlightPhase::Flying);
  CHECK(b.emu.stats().com_lost_events == 0);
}

TEST_CASE("navdata_options must be an integer in range, anything else keeps the old mask",
          "[drone-sim][safety]") {
  Bench b;
  b.wake();
  b.config("general:navdata_demo", "TRUE");
  b.config("general:navdata_options", "3");  // demo + time
  uint32_t invalid = 0;
  for (const char* bad :
       {"1e10", "4294967296", "-1", "3.5", "0x3", "", " 3", "99999999999999999999999"}) {
    CAPTURE(bad);
    b.config("general:navdata_options", bad);
    CHECK(b.emu.stats().config_invalid == ++invalid);
    b.run(0.2);
    const auto p = b.last();
    CHECK(p.has_demo);
    CHECK(p.has_time);
  }
  b.config("general:navdata_options", "4294967295");  // every option: accepted
  CHECK(b.emu.stats().config_invalid == invalid);
  b.config("general:navdata_options", "1");  // demo only
  b.run(0.2);
  CHECK(b.last().has_demo);
  CHECK_FALSE(b.last().has_time);
}
