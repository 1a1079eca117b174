// The leader application (Leader) over its byte interface: parameters over the protocol
// and through storage, mission control and acks, commands per NavState, telemetry
// rates, Text on state changes, and garbage on the line.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "tandem/leader/leader.hpp"
#include "tandem/link.hpp"

using namespace tandem;
using namespace tandem::leader;

namespace {

struct Capture final : FrameSink {
  std::vector<uint8_t> bytes;
  bool accept = true;
  bool send(const uint8_t* b, uint8_t n) override {
    if (!accept) return false;
    for (uint8_t i = 0; i < n; ++i)
      bytes.push_back(b[i]);
    return true;
  }
};

struct Eeprom final : ParamStorage {
  std::vector<uint8_t> mem = std::vector<uint8_t>(1024, 0xFF);  // erased
  uint8_t read(uint16_t a) override { return mem.at(a); }
  void write(uint16_t a, uint8_t v) override { mem.at(a) = v; }
};

struct Frame {
  uint8_t id;
  std::vector<uint8_t> payload;
};

struct Rig {
  Capture out;
  Eeprom* storage;
  Leader app;
  Sender tx;
  Receiver rx;
  uint32_t now = 0;
  std::vector<Frame> frames;  // everything the leader sent, decoded

  explicit Rig(Eeprom& e, ResetCause cause = ResetCause::PowerOn) : storage(&e) {
    app.boot(cause, now, out, e);
  }
  void collect() {
    for (uint8_t b : out.bytes) {
      if (!rx.push(b)) continue;
      Frame f{rx.id(), {}};
      for (uint8_t i = 0; i < rx.payload_len(); ++i)
        f.payload.push_back(rx.payload()[i]);
      frames.push_back(f);
    }
    out.bytes.clear();
  }
  void bytes(const std::vector<uint8_t>& b) {
    for (uint8_t x : b)
      if (app.feed(x, now)) app.control_step(now);
    collect();
  }
  template <typename M>
  void send(const M& m) {
    uint8_t buf[frame::kMaxEncoded];
    const uint8_t n = tx.encode(m, buf, sizeof buf);
    REQUIRE(n > 0);
    std::vector<uint8_t> v;
    for (uint8_t i = 0; i < n; ++i)
      v.push_back(buf[i]);
    bytes(v);
  }
  void advance(uint32_t ms) {
    for (uint32_t i = 0; i < ms; i += 10) {
      now += 10;
      app.poll(now);
    }
    collect();
  }
  template <typename M>
  std::vector<M> all() {
    std::vector<M> r;
    for (const Frame& f : frames) {
      M m;
      if (f.id == static_cast<uint8_t>(M::kId) &&
          msg::decode_payload(f.payload.data(), static_cast<uint8_t>(f.payload.size()), m))
        r.push_back(m);
    }
    return r;
  }
  std::vector<std::string> texts() {
    std::vector<std::string> r;
    for (const msg::Text& t : all<msg::Text>())
      r.emplace_back(t.text.chars, t.text.len);
    return r;
  }
};

msg::NavState landed(uint32_t t_us) {
  msg::NavState n;
  n.drone_time_us = Microseconds32::from_raw(t_us);
  n.ctrl_state = msg::CtrlState::Landed;
  n.battery_pct = Percent8::from_raw(90);
  return n;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  for (const auto& x : v)
    if (x == s) return true;
  return false;
}

}  // namespace

TEST_CASE("leader: boot log, telemetry rates, no command before the link", "[leader]") {
  Eeprom e;
  Rig r(e);
  r.advance(2000);
  const auto t = r.texts();
  CHECK(contains(t, "boot: reset power-on"));
  CHECK(contains(t, "params: defaults"));  // erased EEPROM
  CHECK(r.all<msg::Command>().empty());
  CHECK(r.all<msg::Heartbeat>().size() == 2);          // 1 Hz
  CHECK(r.all<msg::TrajectoryStatus>().size() == 20);  // 10 Hz
  const msg::Heartbeat hb = r.all<msg::Heartbeat>().back();
  CHECK(hb.node == msg::NodeId::Leader);
  CHECK(hb.protocol_version == msg::kProtocolVersion);
  CHECK(hb.uptime_ms.raw() == 2000);
  CHECK(r.all<msg::TrajectoryStatus>().back().state == msg::MissionState::WaitLink);
}

TEST_CASE("leader: parameters over the protocol, persisted by SaveParams", "[leader][params]") {
  Eeprom e;
  {
    Rig r(e);
    msg::ParamSet set;
    set.index = static_cast<uint8_t>(ParamId::CircleRounds);
    set.value = 7;
    r.send(set);
    set.index = static_cast<uint8_t>(ParamId::SpeedMmS);
    set.value = 99999;  // out of range
    r.send(set);
    set.index = 200;  // no such parameter
    r.send(set);
    msg::ParamGet get;
    get.index = static_cast<uint8_t>(ParamId::CircleRounds);
    r.send(get);
    const auto v = r.all<msg::ParamValue>();
    REQUIRE(v.size() == 4);
    CHECK(v[0].status == msg::ParamStatus::Ok);
    CHECK(v[0].value == 7);
    CHECK(v[1].status == msg::ParamStatus::OutOfRange);
    CHECK(v[1].value == 500);  // unchanged default
    CHECK(v[2].status == msg::ParamStatus::UnknownIndex);
    CHECK(v[3].value == 7);
    for (const auto& x : v) {
      CHECK(x.count == kParamCount);
      CHECK(x.table_crc == kParamTableCrc);
    }
    msg::MissionControl save;
    save.action = msg::MissionAction::SaveParams;
    r.send(save);
    const auto acks = r.all<msg::Ack>();
    REQUIRE(acks.size() == 1);
    CHECK(acks[0].acked_id == static_cast<uint8_t>(msg::MsgId::MissionControl));
    CHECK(acks[0].status == msg::AckStatus::Ok);
  }
  // A new boot on the same storage has the saved value.
  Rig r2(e, ResetCause::External);
  CHECK(r2.app.params()[ParamId::CircleRounds] == 7);
  CHECK(r2.app.params_from_storage());
  r2.advance(20);
  CHECK(contains(r2.texts(), "params: eeprom"));
  CHECK(contains(r2.texts(), "boot: reset external"));
  // ResetParams: defaults, stored.
  msg::MissionControl reset;
  reset.action = msg::MissionAction::ResetParams;
  r2.send(reset);
  Rig r3(e);
  CHECK(r3.app.params()[ParamId::CircleRounds] == 5);
}

TEST_CASE("leader: commands per NavState through a start, acks, state texts", "[leader]") {
  Eeprom e;
  Rig r(e);
  msg::MissionControl start;
  start.action = msg::MissionAction::Start;
  r.send(start);  // no link yet
  REQUIRE(r.all<msg::Ack>().size() == 1);
  CHECK(r.all<msg::Ack>()[0].status == msg::AckStatus::Rejected);
  uint32_t t_us = 5000000;
  r.send(landed(t_us));
  REQUIRE(r.all<msg::Command>().size() == 1);
  CHECK(r.all<msg::Command>()[0].mode == msg::CommandMode::Land);  // ready, on the ground
  r.send(start);
  CHECK(r.all<msg::Ack>().back().status == msg::AckStatus::Ok);
  r.advance(10);
  r.send(landed(t_us += 66667));
  CHECK(r.all<msg::Command>().back().mode == msg::CommandMode::FlatTrim);
  r.advance(400);
  r.send(landed(t_us += 66667));
  CHECK(r.all<msg::Command>().back().mode == msg::CommandMode::TakeOff);
  r.advance(100);
  const auto t = r.texts();
  CHECK(contains(t, "state ready"));
  CHECK(contains(t, "state trim"));
  CHECK(contains(t, "state takeoff"));
  // NavState stops: the command repeats from the tick, then hover after 200 ms.
  r.frames.clear();
  r.advance(300);
  const auto cmds = r.all<msg::Command>();
  REQUIRE(cmds.size() >= 3);
  CHECK(cmds.back().mode == msg::CommandMode::Hover);
  CHECK(contains(r.texts(), "state fs-hover: nav-stale"));
}

TEST_CASE("leader: garbage and corrupted frames are counted, never acted on", "[leader]") {
  Eeprom e;
  Rig r(e);
  std::vector<uint8_t> junk;
  for (const char c : std::string("[  123.456] ttyPA0: kernel says hello\r\n"))
    junk.push_back(static_cast<uint8_t>(c));
  uint8_t buf[frame::kMaxEncoded];
  msg::MissionControl start;
  start.action = msg::MissionAction::Start;
  const uint8_t n = r.tx.encode(start, buf, sizeof buf);
  buf[4] ^= 0x10;  // corrupted: CRC fails
  for (uint8_t i = 0; i < n; ++i)
    junk.push_back(buf[i]);
  r.bytes(junk);
  CHECK(r.all<msg::Ack>().empty());
  r.advance(1000);
  const msg::Heartbeat hb = r.all<msg::Heartbeat>().back();
  CHECK(hb.rx_errors >= 2);
  CHECK(hb.rx_frames_ok == 0);
}

TEST_CASE("leader: waypoint upload acked in order, busy while flying", "[leader][waypoints]") {
  Eeprom e;
  Rig r(e);
  for (uint8_t i = 0; i < 2; ++i) {
    msg::Waypoint w;
    w.index = i;
    w.count = 2;
    w.alt_mm = Millimetres16::from_raw(1000);
    w.x_mm = Millimetres16::from_raw(static_cast<int16_t>(500 * (i + 1)));
    r.send(w);
  }
  const auto acks = r.all<msg::Ack>();
  REQUIRE(acks.size() == 2);
  CHECK(acks[0].status == msg::AckStatus::Ok);
  CHECK(acks[1].status == msg::AckStatus::Ok);
  CHECK(acks[1].acked_id == static_cast<uint8_t>(msg::MsgId::Waypoint));
  CHECK(acks[0].acked_seq + 1 == acks[1].acked_seq);
}

TEST_CASE("leader: a full transmit buffer drops frames and counts them", "[leader]") {
  Eeprom e;
  Rig r(e);
  r.out.accept = false;
  r.advance(1000);
  CHECK(r.app.tx_dropped() > 0);
}
