// Freestanding C++14: builds for the AVR as well as for ARM and the host.
#include "common_vectors.hpp"

#include "tandem/angle16.hpp"
#include "tandem/crc16.hpp"
#include "tandem/fixed.hpp"
#include "tandem/frame.hpp"
#include "tandem/link.hpp"
#include "tandem/messages.hpp"
#include "tandem/units.hpp"

namespace tandem {
namespace vectors {
namespace {

// Deterministic inputs: xorshift32, fixed seed per group.
class Rng {
 public:
  explicit Rng(uint32_t seed) : s_(seed) {}
  uint32_t next() {
    s_ ^= s_ << 13;
    s_ ^= s_ >> 17;
    s_ ^= s_ << 5;
    return s_;
  }
  int16_t i16() { return static_cast<int16_t>(static_cast<uint16_t>(next() >> 16) - 32768); }
  int32_t i32() {
    const uint32_t u = next();
    return u >= 0x80000000ul ? -static_cast<int32_t>(~u) - 1 : static_cast<int32_t>(u);
  }
  // A signed value with a random magnitude of 0..bits bits, so small and large both occur.
  int32_t scaled(uint8_t max_bits) {
    const uint8_t bits = static_cast<uint8_t>(next() % (max_bits + 1u));
    const int32_t v = i32();
    return bits >= 31 ? v : v % (static_cast<int32_t>(1) << bits);
  }

 private:
  uint32_t s_;
};

// CRC-16 digest of a stream of results, fed least significant byte first.
class Digest {
 public:
  void u8(uint8_t v) {
    crc_ = crc16_update(crc_, v);
    ++count_;
  }
  void u16(uint16_t v) {
    crc_ = crc16_update(crc_, static_cast<uint8_t>(v & 0xFFu));
    crc_ = crc16_update(crc_, static_cast<uint8_t>(v >> 8));
    ++count_;
  }
  void u32(uint32_t v) {
    for (uint8_t i = 0; i < 4; ++i)
      crc_ = crc16_update(crc_, static_cast<uint8_t>((v >> (8 * i)) & 0xFFu));
    ++count_;
  }
  void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  uint16_t crc() const { return crc_; }
  uint32_t count() const { return count_; }

 private:
  uint16_t crc_ = kCrc16Init;
  uint32_t count_ = 0;
};

// Minimal formatting: no printf on the AVR.
class Line {
 public:
  Line& str(const char* s) {
    while (*s != '\0' && n_ < sizeof buf_ - 1)
      buf_[n_++] = *s++;
    buf_[n_] = '\0';
    return *this;
  }
  Line& hex(uint32_t v, uint8_t digits) {
    for (int8_t i = static_cast<int8_t>(digits - 1); i >= 0; --i) {
      const uint8_t d = static_cast<uint8_t>((v >> (4 * i)) & 0xFu);
      put(static_cast<char>(d < 10 ? '0' + d : 'a' + d - 10));
    }
    return *this;
  }
  Line& dec(int32_t v) {
    char tmp[12];
    uint8_t k = 0;
    uint32_t u = v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
    do {
      tmp[k++] = static_cast<char>('0' + u % 10u);
      u /= 10u;
    } while (u != 0 && k < sizeof tmp);
    if (v < 0) put('-');
    while (k > 0)
      put(tmp[--k]);
    return *this;
  }
  const char* c_str() const { return buf_; }

 private:
  void put(char c) {
    if (n_ < sizeof buf_ - 1) {
      buf_[n_++] = c;
      buf_[n_] = '\0';
    }
  }
  char buf_[72] = {};
  uint8_t n_ = 0;
};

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
    Line l;
    l.str("group ")
        .str(name)
        .str(" n=")
        .dec(static_cast<int32_t>(d.count()))
        .str(" crc=")
        .hex(d.crc(), 4);
    out_.line(l.c_str());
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

}  // namespace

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

}  // namespace vectors
}  // namespace tandem
