// Test vectors of the leader core, run natively and under simavr: each group prints
// "group <name> n=<count> crc=<crc16 of the results>"; a host test requires the AVR's
// lines to equal the native ones byte for byte. That proves the core's integer maths
// (16-bit int, 32-bit double on the AVR) gives exactly the results the host unit tests
// checked, for every figure, the odometry, the controller, the mission, the parameter
// image and the whole application's output bytes.
// Freestanding C++14: the same source runs on the AVR and on the host.
#include "tandem/crc16.hpp"
#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"
#include "tandem/leader/controller.hpp"
#include "tandem/leader/leader.hpp"
#include "tandem/leader/mission.hpp"
#include "tandem/leader/motion_profile.hpp"
#include "tandem/leader/odometry.hpp"
#include "tandem/leader/params.hpp"
#include "tandem/leader/trajectory.hpp"
#include "tandem/link.hpp"
#include "tandem/test/vectors.hpp"

namespace tandem {
namespace leader_vectors {
namespace {

using leader::ParamId;

using test::Digest;
using test::Rng;
using test::Sink;

void digest(Digest& d, const leader::Setpoint& s) {
  d.i32(s.x.raw());
  d.i32(s.y.raw());
  d.i16(s.vx.raw());
  d.i16(s.vy.raw());
  d.i16(s.ax.raw());
  d.i16(s.ay.raw());
  d.i16(s.alt.raw());
  d.u16(s.yaw.raw());
  d.i16(s.yaw_rate.raw());
  d.u8(s.repetition);
  d.u8(s.done ? 1 : 0);
}

// The leader groups count bytes (the common ones count values).
void print(Sink& out, const Digest& d, const char* name) {
  test::print_group(out, name, d.bytes(), d.crc());
}

void set(leader::Params& p, ParamId id, int32_t v) {
  p.set(static_cast<uint8_t>(id), v);
}

// The leader's angle and integer maths: the one sine (every binary angle), the mrad
// conversions and the square root.
void maths(Sink& out) {
  Digest d;
  for (uint32_t raw = 0; raw < 65536u; ++raw) {
    const Angle16 a = Angle16::from_raw(static_cast<uint16_t>(raw));
    d.i16(leader::sin_q14(a));
    d.i16(leader::cos_q14(a));
  }
  Rng r(29);
  for (uint16_t k = 0; k < 3000; ++k) {
    d.u16(leader::angle_from_mrad(static_cast<int16_t>(r.next() >> 16)).raw());
    d.i16(leader::steps_to_mrad(static_cast<int16_t>(r.next() >> 16)));
    const uint32_t v = r.next() >> (r.next() % 32u);
    d.u16(leader::isqrt32(v));
  }
  d.u16(leader::isqrt32(0xFFFFFFFFul));
  print(out, d, "maths");
}

void profile(Sink& out) {
  Digest d;
  const uint32_t lengths_mm[] = {5, 300, 1500, 31416, 100000};
  const uint16_t speeds[] = {50, 500, 2000};
  const uint16_t accels[] = {50, 400, 2000};
  for (uint32_t len : lengths_mm)
    for (uint16_t v : speeds)
      for (uint16_t a : accels) {
        leader::MotionProfile m;
        d.u8(m.plan(len << 8, v, a) ? 1 : 0);
        d.u32(m.duration_us());
        d.u32(m.length_q8());
        d.u16(m.peak_speed_mm_s());
        d.u16(m.peak_accel_mm_s2());
        for (uint32_t k = 0; k <= 40; ++k)
          d.u32(m.at(m.duration_us() / 40u * k + k * 7u));
      }
  print(out, d, "profile");
}

void figure(Sink& out, const char* name, const leader::Params& p, const leader::WaypointList* w) {
  Digest d;
  leader::Trajectory t;
  d.u8(static_cast<uint8_t>(t.plan(p, w)));
  d.u32(t.duration_us());
  const uint32_t n = 300;
  for (uint32_t k = 0; k <= n; ++k)
    digest(d, t.at(t.duration_us() / n * k + (k % 3u) * 12345u));
  print(out, d, name);
}

void figures(Sink& out) {
  leader::Params p;
  set(p, ParamId::Shape, 1);
  figure(out, "line", p, nullptr);
  set(p, ParamId::LineLengthMm, 300);
  set(p, ParamId::SpeedMmS, 1200);
  figure(out, "line-short", p, nullptr);
  set(p, ParamId::Shape, 2);
  set(p, ParamId::SpeedMmS, 500);
  figure(out, "circle", p, nullptr);
  set(p, ParamId::CircleDiameterMm, 9000);
  set(p, ParamId::CircleRounds, 3);
  set(p, ParamId::SpeedMmS, 1800);
  figure(out, "circle-big", p, nullptr);
  set(p, ParamId::Shape, 3);
  figure(out, "eight", p, nullptr);
  set(p, ParamId::Shape, 0);
  figure(out, "hover", p, nullptr);
  leader::WaypointList list;
  Rng r(7);
  for (uint8_t i = 0; i < 12; ++i) {
    msg::Waypoint w;
    w.index = i;
    w.count = 12;
    w.x_mm = Millimetres16::from_raw(r.range(-16000, 16000));
    w.y_mm = Millimetres16::from_raw(r.range(-16000, 16000));
    w.alt_mm = Millimetres16::from_raw(r.range(300, 3000));
    w.yaw_mrad = Milliradians16::from_raw(r.range(-3141, 3141));
    w.speed_mm_s = MmPerS16::from_raw(r.range(0, 2000));
    w.hold_ms = Milliseconds16::from_raw(static_cast<uint16_t>(r.range(0, 3000)));
    list.accept(w);
  }
  set(p, ParamId::Shape, 4);
  figure(out, "waypoints", p, &list);
}

msg::NavState nav(Rng& r, uint32_t t_us, uint16_t seq) {
  msg::NavState n;
  n.drone_time_us = Microseconds32::from_raw(t_us);
  n.navdata_seq = seq;
  n.yaw_mrad = Milliradians16::from_raw(r.range(-3142, 3141));
  n.vx_mm_s = MmPerS16::from_raw(r.range(-4000, 4000));
  n.vy_mm_s = MmPerS16::from_raw(r.range(-4000, 4000));
  n.altitude_mm = Millimetres16::from_raw(r.range(0, 3000));
  return n;
}

void odometry(Sink& out) {
  Digest d;
  Rng r(11);
  leader::Odometry o;
  uint32_t t = 4294000000u;  // wraps
  for (uint16_t k = 0; k < 2000; ++k) {
    t += static_cast<uint32_t>(r.range(1000, 20000)) * (k % 97u == 0 ? 40u : 4u);
    d.u32(o.update(nav(r, t, k)));
    d.i32(o.x().raw());
    d.i32(o.y().raw());
    d.i16(o.vx().raw());
    d.i16(o.vy().raw());
    d.u16(o.yaw().raw());
    d.i32(o.yaw_unwrapped());
    if (k % 500u == 0) o.reset();
  }
  print(out, d, "odometry");
}

void controller(Sink& out) {
  Digest d;
  Rng r(13);
  leader::Params p;
  leader::ControlIntegral integral;
  for (uint16_t k = 0; k < 1500; ++k) {
    leader::Setpoint s;
    s.x = MillimetresQ8::from_raw(static_cast<int32_t>(r.next() % 20000000u) - 10000000);
    s.y = MillimetresQ8::from_raw(static_cast<int32_t>(r.next() % 20000000u) - 10000000);
    s.vx = MmPerS16::from_raw(r.range(-3000, 3000));
    s.vy = MmPerS16::from_raw(r.range(-3000, 3000));
    s.ax = MmPerS2_16::from_raw(r.range(-2000, 2000));
    s.ay = MmPerS2_16::from_raw(r.range(-2000, 2000));
    s.alt = Millimetres16::from_raw(r.range(300, 2500));
    s.yaw = leader::angle_from_mrad(r.range(-3142, 3141));
    s.yaw_rate = MradPerS16::from_raw(r.range(-2000, 2000));
    leader::Estimate e;
    e.x = MillimetresQ8::from_raw(static_cast<int32_t>(r.next() % 20000000u) - 10000000);
    e.y = MillimetresQ8::from_raw(static_cast<int32_t>(r.next() % 20000000u) - 10000000);
    e.vx = MmPerS16::from_raw(r.range(-3000, 3000));
    e.vy = MmPerS16::from_raw(r.range(-3000, 3000));
    e.yaw = leader::angle_from_mrad(r.range(-3142, 3141));
    e.alt = Millimetres16::from_raw(r.range(0, 3000));
    if (k % 100u == 0) {
      set(p, ParamId::PosKpMmS2PerM, r.range(0, 10000));
      set(p, ParamId::PosKdMmS2PerMS, r.range(0, 10000));
      set(p, ParamId::TiltLimitPct, r.range(5, 100));
      set(p, ParamId::PosKiMmS3PerM, r.range(0, 5000));
      set(p, ParamId::PosILimitMmS2, r.range(0, 2000));
    }
    // Every other step with the integral, over up to the longest interval (Q16 s).
    const uint16_t dt_q16 = static_cast<uint16_t>(r.next() % 32769u);
    const leader::ControlOutput c =
        k % 2u == 0 ? leader::control(s, e, leader::control_scale(p))
                    : leader::control(s, e, leader::control_scale(p), &integral, dt_q16);
    d.i16(c.roll.raw());
    d.i16(c.pitch.raw());
    d.i16(c.gaz.raw());
    d.i16(c.yaw_rate.raw());
    d.i32(integral.accel_mm_s2_q16[0]);
    d.i32(integral.accel_mm_s2_q16[1]);
  }
  print(out, d, "controller");
}

// The whole application: a scripted session (parameters, start, a flight's worth of
// NavStates with the drone climbing and moving, garbage) digested from its output bytes.
class DigestSink final : public leader::FrameSink {
 public:
  explicit DigestSink(Digest& d) : d_(d) {}
  bool send(const uint8_t* b, uint8_t n) override {
    for (uint8_t i = 0; i < n; ++i)
      d_.u8(b[i]);
    return true;
  }

 private:
  Digest& d_;
};

class RamStorage final : public leader::ParamStorage {
 public:
  uint8_t read(uint16_t a) override { return a < sizeof mem_ ? mem_[a] : 0xFF; }
  void write(uint16_t a, uint8_t v) override {
    if (a < sizeof mem_) mem_[a] = v;
  }

 private:
  uint8_t mem_[leader::kParamImageSize] = {};
};

template <typename M>
void feed(leader::Leader& app, Sender& tx, const M& m, uint32_t now) {
  uint8_t buf[frame::kMaxEncoded];
  const uint8_t n = tx.encode(m, buf, sizeof buf);
  for (uint8_t i = 0; i < n; ++i)
    if (app.feed(buf[i], now)) app.control_step(now);
}

void application(Sink& out) {
  Digest d;
  DigestSink sink(d);
  RamStorage storage;
  leader::Leader app;
  Sender tx;
  Rng r(17);
  uint32_t now = 0;
  app.boot(leader::ResetCause::PowerOn, now, sink, storage);
  msg::ParamSet ps;
  ps.index = static_cast<uint8_t>(ParamId::Shape);
  ps.value = 2;
  feed(app, tx, ps, now);
  ps.index = static_cast<uint8_t>(ParamId::SettleTimeMs);
  ps.value = 500;
  feed(app, tx, ps, now);
  msg::MissionControl mc;
  mc.action = msg::MissionAction::SaveParams;
  feed(app, tx, mc, now);
  msg::NavState n;
  n.ctrl_state = msg::CtrlState::Landed;
  n.battery_pct = Percent8::from_raw(90);
  uint32_t t_us = 12000000;
  for (uint16_t k = 0; k < 900; ++k) {  // 60 s at 15 Hz, 10 ms ticks in between
    for (uint8_t j = 0; j < 7; ++j) {
      now += 10;
      app.poll(now);
    }
    if (k == 20) {
      mc.action = msg::MissionAction::Start;
      feed(app, tx, mc, now);
    }
    if (k == 40) {
      n.ctrl_state = msg::CtrlState::Hovering;
      n.flags.bits = msg::NavFlags::kFlying;
      n.altitude_mm = Millimetres16::from_raw(800);
    }
    if (k > 40) {
      n.vx_mm_s = MmPerS16::from_raw(r.range(-600, 600));
      n.vy_mm_s = MmPerS16::from_raw(r.range(-600, 600));
      n.yaw_mrad = Milliradians16::from_raw(static_cast<int16_t>((k * 37) % 6283 - 3141));
    }
    t_us += 66667;
    n.drone_time_us = Microseconds32::from_raw(t_us);
    n.navdata_seq = k;
    if (k % 131u != 7u) feed(app, tx, n, now);  // a few lost frames
    if (k % 200u == 3u) {
      const uint8_t junk[] = {0x41, 0x00, 0x13, 0x37, 0xFF, 0x00};
      for (uint8_t b : junk)
        app.feed(b, now);
    }
  }
  print(out, d, "application");
}

void params_image(Sink& out) {
  Digest d;
  leader::Params p;
  uint8_t image[leader::kParamImageSize];
  p.to_image(image);
  for (uint8_t b : image)
    d.u8(b);
  d.u16(leader::kParamTableCrc);
  print(out, d, "param-image");
}

}  // namespace
}  // namespace leader_vectors

int test::run_vectors(test::Sink& out) {
  using namespace leader_vectors;
  maths(out);
  profile(out);
  figures(out);
  odometry(out);
  controller(out);
  params_image(out);
  application(out);
  return 0;  // no self-checks: the host compares the lines
}

}  // namespace tandem
