// Test vectors of the common layer, run identically on x86, under qemu-arm and under
// simavr. Each group prints one line "group <name> n=<count> crc=<crc16 of results>";
// the host test requires the three targets' lines to be byte-identical, which proves
// the fixed-point results bit-exact across 8-, 32- and 64-bit targets. Self-checks
// against known values print "FAIL ..." lines; the last line is the verdict.
// Freestanding C++14: builds for the AVR as well as for ARM and the host.
#include "tandem/angle16.hpp"
#include "tandem/crc16.hpp"
#include "tandem/fixed.hpp"
#include "tandem/frame.hpp"
#include "tandem/link.hpp"
#include "tandem/messages.hpp"
#include "tandem/test/vectors.hpp"
#include "tandem/units.hpp"

namespace tandem {
namespace vectors {
namespace {

using test::Digest;
using test::Line;
using test::Rng;
using test::Sink;

class Checker {
 public:
  explicit Checker(Sink& out) : out_(out) {}
  void expect(bool ok, const char* what, int32_t got) {
    if (ok) return;
    ++failures_;
    Line l;
    l.str("FAIL ").str(what).str(" got=").dec(got);
    out_.line(l.c_str());
  }
  void group(const char* name, const Digest& d) {
    test::print_group(out_, name, d.values(), d.crc());
  }
  int failures() const { return failures_; }

 private:
  Sink& out_;
  int failures_ = 0;
};

using Q15 = CmdFraction;

void group_fixed_q15(Checker& c) {
  Digest d;
  Rng rng(0x1234567u);
  for (int i = 0; i < 600; ++i) {
    const Q15 a = Q15::from_raw(rng.i16());
    const Q15 b = Q15::from_raw(rng.i16());  // (separate statements: sequenced draws)
    d.i16((a + b).raw());
    d.i16((a - b).raw());
    d.i16((-a).raw());
    d.i32(a.round_to_int());
  }
  c.group("fixed_q15", d);
}

void group_fixed_units(Checker& c) {
  Digest d;
  Rng rng(0xBADC0DEu);
  for (int i = 0; i < 600; ++i) {
    const MillimetresQ8 pos = MillimetresQ8::from_raw(rng.scaled(31));
    const MillimetresQ8 step = MillimetresQ8::from_raw(rng.scaled(31));
    d.i32((pos + step).raw());
    d.i32((pos - step).raw());
    d.i32(Millimetres32::from_int(rng.scaled(31)).raw());
    d.i32(MillimetresQ8::from_int(rng.scaled(23)).raw());
    d.i32(pos.round_to_int());
  }
  c.group("fixed_units", d);
}

void group_fixed_edges(Checker& c) {
  Digest d;
  const Q15 mn = Q15::min();
  const Q15 mx = Q15::max();
  c.expect((mn - mx).raw() == mn.raw(), "sub saturates low", (mn - mx).raw());
  c.expect((mx + mx).raw() == mx.raw(), "add saturates high", (mx + mx).raw());
  c.expect((-mn).raw() == mx.raw(), "neg of min saturates", (-mn).raw());
  c.expect(Q15::from_ratio<-4, 5>().raw() == -26214, "from_ratio -0.8",
           Q15::from_ratio<-4, 5>().raw());
  c.expect(Q15::from_ratio<1, 2>().raw() == 16384, "from_ratio 0.5", Q15::from_ratio<1, 2>().raw());
  // Ties round away from zero: 1.5 and -1.5.
  using Q1 = Fixed<int16_t, 1, unit::FractionOfMax>;
  c.expect(Q1::from_raw(3).round_to_int() == 2, "tie +1.5", Q1::from_raw(3).round_to_int());
  c.expect(Q1::from_raw(-3).round_to_int() == -2, "tie -1.5", Q1::from_raw(-3).round_to_int());
  d.i32(Millimetres32::from_int(INT32_MAX).raw());
  d.i16(Millimetres16::from_int(100000).raw());
  d.i16(Millimetres16::from_int(-100000).raw());
  c.group("fixed_edges", d);
}

// The binary-angle type: wrapping arithmetic and the shortest turn (the maths on angles
// is the leader core's, in tests/vectors/leader_vectors.cpp).
void group_angle16(Checker& c) {
  Digest d;
  Rng rng(0x7A11u);
  for (int i = 0; i < 3000; ++i) {
    const Angle16 from = Angle16::from_raw(static_cast<uint16_t>(rng.next()));
    const Angle16 to = Angle16::from_raw(static_cast<uint16_t>(rng.next()));
    d.u16((from + to).raw());
    d.u16((from - to).raw());
    d.u16((-from).raw());
    d.i16(shortest_turn(from, to));
  }
  c.expect(Angle16::from_turns<1, 4>().raw() == 16384u, "quarter turn",
           Angle16::from_turns<1, 4>().raw());
  c.expect(Angle16::from_turns<-1, 8>().raw() == 57344u, "-1/8 turn",
           Angle16::from_turns<-1, 8>().raw());
  c.expect(shortest_turn(Angle16::from_turns<3, 8>(), Angle16::from_turns<-3, 8>()) == 16384,
           "across pi", shortest_turn(Angle16::from_turns<3, 8>(), Angle16::from_turns<-3, 8>()));
  c.group("angle16", d);
}

void group_crc_frame(Checker& c) {
  Digest d;
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  c.expect(crc16(check, sizeof check) == 0x29B1u, "crc16 check value", crc16(check, sizeof check));
  Rng rng(0xF4A3Eu);
  uint8_t payload[frame::kMaxPayload];
  uint8_t wire[frame::kMaxEncoded];
  frame::Decoder dec;
  int roundtrip_fail = 0;
  for (int i = 0; i < 400; ++i) {
    const uint8_t len = static_cast<uint8_t>(rng.next() % (frame::kMaxPayload + 1u));
    for (uint8_t k = 0; k < len; ++k) {
      const bool zero = rng.next() % 4u == 0;
      payload[k] = zero ? 0 : static_cast<uint8_t>(rng.next());
    }
    const uint8_t id = static_cast<uint8_t>(rng.next());
    const uint8_t seq = static_cast<uint8_t>(i);
    const uint8_t n = frame::encode(id, seq, payload, len, wire, sizeof wire);
    if (n != frame::encoded_size(len)) ++roundtrip_fail;
    for (uint8_t k = 0; k < n; ++k)
      d.u8(wire[k]);
    bool got = false;
    for (uint8_t k = 0; k < n; ++k)
      got = dec.push(wire[k]) || got;
    if (!got || dec.id() != id || dec.seq() != seq || dec.payload_len() != len) {
      ++roundtrip_fail;
    } else {
      for (uint8_t k = 0; k < len; ++k)
        roundtrip_fail += dec.payload()[k] != payload[k] ? 1 : 0;
    }
  }
  c.expect(roundtrip_fail == 0, "frame round trip", roundtrip_fail);
  // Garbage between frames: decoder statistics are part of the digest.
  for (int i = 0; i < 3000; ++i)
    dec.push(static_cast<uint8_t>(rng.next()));
  const frame::DecoderStats& s = dec.stats();
  d.u16(s.frames_ok);
  d.u16(s.too_long);
  d.u16(s.too_short);
  d.u16(s.cobs_error);
  d.u16(s.crc_error);
  c.group("crc_frame", d);
}

void group_messages(Checker& c) {
  Digest d;
  Rng rng(0x3E55A6Eu);
  Sender tx;
  Receiver rx;
  uint8_t wire[frame::kMaxEncoded];
  int fails = 0;
  for (int i = 0; i < 300; ++i) {
    msg::NavState n;
    n.drone_time_us = Microseconds32::from_raw(rng.next());
    n.navdata_seq = static_cast<uint16_t>(rng.next());
    n.flags.bits = static_cast<uint16_t>(rng.next() & msg::NavFlags::kDefined);
    n.ctrl_state = static_cast<msg::CtrlState>(rng.next() % 10u);
    n.ctrl_minor = static_cast<uint8_t>(rng.next());
    n.battery_pct = Percent8::from_raw(static_cast<uint8_t>(rng.next() % 101u));
    n.roll_mrad = Milliradians16::from_raw(rng.i16());
    n.pitch_mrad = Milliradians16::from_raw(rng.i16());
    n.yaw_mrad = Milliradians16::from_raw(rng.i16());
    n.altitude_mm = Millimetres16::from_raw(rng.i16());
    n.vx_mm_s = MmPerS16::from_raw(rng.i16());
    n.vy_mm_s = MmPerS16::from_raw(rng.i16());
    n.vz_mm_s = MmPerS16::from_raw(rng.i16());
    const uint8_t len = tx.encode(n, wire, sizeof wire);
    for (uint8_t k = 0; k < len; ++k)
      d.u8(wire[k]);
    bool got = false;
    msg::NavState back;
    for (uint8_t k = 0; k < len; ++k) {
      if (rx.push(wire[k])) got = rx.decode(back);
    }
    if (!got || back.drone_time_us != n.drone_time_us || back.vz_mm_s != n.vz_mm_s ||
        !(back.flags == n.flags) || back.ctrl_state != n.ctrl_state ||
        back.yaw_mrad != n.yaw_mrad) {
      ++fails;
    }

    msg::Command cmd;
    cmd.mode = static_cast<msg::CommandMode>(rng.next() % 7u);
    cmd.roll = CmdFraction::from_raw(rng.i16());
    cmd.pitch = CmdFraction::from_raw(rng.i16());
    cmd.gaz = CmdFraction::from_raw(rng.i16());
    cmd.yaw_rate = CmdFraction::from_raw(rng.i16());
    const uint8_t len2 = tx.encode(cmd, wire, sizeof wire);
    for (uint8_t k = 0; k < len2; ++k)
      d.u8(wire[k]);
    msg::Command cback;
    got = false;
    for (uint8_t k = 0; k < len2; ++k) {
      if (rx.push(wire[k])) got = rx.decode(cback);
    }
    if (!got || cback.mode != cmd.mode || cback.roll != cmd.roll || cback.yaw_rate != cmd.yaw_rate)
      ++fails;
  }
  msg::Text t;
  t.severity = msg::Severity::Warning;
  t.text.assign("kernel text must not break framing");
  const uint8_t len = tx.encode(t, wire, sizeof wire);
  for (uint8_t k = 0; k < len; ++k)
    d.u8(wire[k]);
  c.expect(fails == 0, "message round trip", fails);
  c.expect(rx.stats().seq_gaps == 0, "no sequence gaps", rx.stats().seq_gaps);
  c.group("messages", d);
}

int run_all(Sink& out) {
  Checker c(out);
  {
    Line l;
    l.str("tandem common vectors, protocol ").dec(msg::kProtocolVersion);
    out.line(l.c_str());
  }
  group_fixed_q15(c);
  group_fixed_units(c);
  group_fixed_edges(c);
  group_angle16(c);
  group_crc_frame(c);
  group_messages(c);
  return c.failures();
}

}  // namespace
}  // namespace vectors

int test::run_vectors(test::Sink& out) {
  return vectors::run_all(out);
}

}  // namespace tandem
