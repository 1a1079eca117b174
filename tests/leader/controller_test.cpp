// Tracking controller: AR.Drone signs (tilt = acceleration; pitch nose-down flies
// forward, roll right flies right), the world->body rotation at several yaws, shortest-
// angle yaw, altitude hold, feed-forward, and the output clamps.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "tandem/leader/angles.hpp"
#include "tandem/leader/controller.hpp"
#include "test_params.hpp"

using namespace tandem;
using namespace tandem::leader;
using test::params;

namespace {
constexpr double kPi = std::numbers::pi;

Setpoint setpoint(double x_mm, double y_mm, int alt_mm = 1000, double yaw_rad = 0) {
  Setpoint s;
  s.x = MillimetresQ8::from_raw(static_cast<int32_t>(std::lround(x_mm * 256)));
  s.y = MillimetresQ8::from_raw(static_cast<int32_t>(std::lround(y_mm * 256)));
  s.alt = Millimetres16::from_raw(static_cast<int16_t>(alt_mm));
  s.yaw = angle_from_mrad(static_cast<int16_t>(std::lround(yaw_rad * 1000)));
  return s;
}
Estimate at(double yaw_rad, int alt_mm = 1000) {
  Estimate e;
  e.yaw = angle_from_mrad(static_cast<int16_t>(std::lround(yaw_rad * 1000)));
  e.alt = Millimetres16::from_raw(static_cast<int16_t>(alt_mm));
  return e;
}
double frac(CmdFraction f) {
  return f.raw() / 32768.0;
}
ControlOutput control(const Setpoint& s, const Estimate& e, const Params& p) {
  return leader::control(s, e, control_scale(p));
}
}  // namespace

TEST_CASE("controller: position error -> tilt towards the setpoint, at any yaw", "[controller]") {
  const Params p = params({{ParamId::PosKpMmS2PerM, 1000},
                           {ParamId::PosKdMmS2PerMS, 0},
                           {ParamId::FfDragMmS2PerMS, 0},
                           {ParamId::TiltLimitPct, 100}});
  // 0.5 m error * 1/s^2 = 500 mm/s^2; full tilt is g * 0.209 rad = 2049 mm/s^2.
  const double k = 500.0 / (9807.0 * 209 / 1000);
  struct Case {
    double yaw_deg, ex, ey, roll, pitch;  // world error (mm) -> expected fractions
  };
  const Case cases[] = {
      {0, 500, 0, 0, -k},   // ahead: nose down
      {0, 0, 500, k, 0},    // to the right: roll right
      {0, -500, 0, 0, k},   // behind: nose up
      {90, 500, 0, -k, 0},  // facing +y, +x is on the left
      {90, 0, 500, 0, -k},  // facing +y, +y is ahead
      {180, 500, 0, 0, k},  // facing -x, +x is behind
      {-90, 500, 0, k, 0},  // facing -y, +x is on the right
      {45, 500, 500, 0, -k * std::sqrt(2.0)},
  };
  for (const Case& c : cases) {
    CAPTURE(c.yaw_deg, c.ex, c.ey);
    const ControlOutput o = control(setpoint(c.ex, c.ey), at(c.yaw_deg * kPi / 180), p);
    CHECK(frac(o.roll) == Approx(c.roll).margin(2e-3));
    CHECK(frac(o.pitch) == Approx(c.pitch).margin(2e-3));
    CHECK(o.gaz.raw() == 0);
  }
}

TEST_CASE("controller: velocity and acceleration feed-forward, damping", "[controller]") {
  const Params p = params({{ParamId::PosKpMmS2PerM, 0},
                           {ParamId::PosKdMmS2PerMS, 2000},
                           {ParamId::FfDragMmS2PerMS, 500},
                           {ParamId::TiltLimitPct, 100}});
  const double full = 9807.0 * 209 / 1000;
  Setpoint s = setpoint(0, 0);
  s.vy = MmPerS16::from_raw(400);
  s.ay = MmPerS2_16::from_raw(300);
  Estimate e = at(0);
  // On the setpoint's velocity: only feed-forward, 300 + 0.5 * 400 = 500 mm/s^2 right.
  e.vy = MmPerS16::from_raw(400);
  CHECK(frac(control(s, e, p).roll) == Approx(500 / full).margin(1e-3));
  // Standing still: + Kd * 400 mm/s = 800 more.
  e.vy = MmPerS16::from_raw(0);
  CHECK(frac(control(s, e, p).roll) == Approx(1300 / full).margin(1e-3));
  // Moving too fast forward with no setpoint velocity: braking = nose up.
  Setpoint still = setpoint(0, 0);
  Estimate fast = at(0);
  fast.vx = MmPerS16::from_raw(500);
  CHECK(frac(control(still, fast, p).pitch) == Approx(1000 / full).margin(1e-3));
}

TEST_CASE("controller: outputs clamped to the configured limits", "[controller]") {
  const Params p =
      params({{ParamId::TiltLimitPct, 40}, {ParamId::YawLimitPct, 30}, {ParamId::GazLimitPct, 50}});
  for (double yaw : {0.0, 0.7, 2.0, -2.5}) {
    const ControlOutput o = control(setpoint(20000, -15000, 2500, yaw + 3), at(yaw, 0), p);
    CHECK(std::fabs(frac(o.roll)) <= 0.40 + 1e-4);
    CHECK(std::fabs(frac(o.pitch)) <= 0.40 + 1e-4);
    CHECK(std::fabs(frac(o.yaw_rate)) <= 0.30 + 1e-4);
    CHECK(frac(o.gaz) == Approx(0.50).margin(1e-4));
    CHECK(std::hypot(frac(o.roll), frac(o.pitch)) > 0.39);  // saturated, not zero
  }
}

TEST_CASE("controller: yaw takes the shortest turn, altitude hold", "[controller]") {
  const Params p = params({{ParamId::YawKpMradSPerRad, 1000},
                           {ParamId::YawLimitPct, 100},
                           {ParamId::AltKpMmSPerM, 1000},
                           {ParamId::GazLimitPct, 100}});
  // Setpoint 170 deg, estimate -170 deg: 20 deg counter-clockwise, not 340 clockwise.
  ControlOutput o = control(setpoint(0, 0, 1000, 170 * kPi / 180), at(-170 * kPi / 180), p);
  CHECK(frac(o.yaw_rate) == Approx(-349.0 / 1745).margin(2e-3));
  o = control(setpoint(0, 0, 1000, -170 * kPi / 180), at(170 * kPi / 180), p);
  CHECK(frac(o.yaw_rate) == Approx(349.0 / 1745).margin(2e-3));
  // Yaw-rate feed-forward adds directly.
  Setpoint s = setpoint(0, 0);
  s.yaw_rate = MradPerS16::from_raw(500);
  CHECK(frac(control(s, at(0), p).yaw_rate) == Approx(500.0 / 1745).margin(2e-3));
  // 300 mm low: climb at 300 mm/s of 700.
  CHECK(frac(control(setpoint(0, 0, 1000), at(0, 700), p).gaz) == Approx(300.0 / 700).margin(2e-3));
  CHECK(frac(control(setpoint(0, 0, 1000), at(0, 1200), p).gaz) ==
        Approx(-200.0 / 700).margin(2e-3));
}

TEST_CASE("controller: the integral grows with error x time, is bounded, freezes at the tilt limit",
          "[controller]") {
  const Params p = params({{ParamId::PosKpMmS2PerM, 0},
                           {ParamId::PosKdMmS2PerMS, 0},
                           {ParamId::FfDragMmS2PerMS, 0},
                           {ParamId::PosKiMmS3PerM, 1000},
                           {ParamId::PosILimitMmS2, 300},
                           {ParamId::TiltLimitPct, 100}});
  const ControlScale k = control_scale(p);
  const double full = 9807.0 * 209 / 1000;
  const uint16_t dt_q16 = 65536 / 16;  // 62.5 ms
  ControlIntegral i;
  // 0.2 m to the right for 1 s at 1 m/s^3 per m: 200 mm/s^2 of integral.
  for (int n = 0; n < 16; ++n)
    leader::control(setpoint(0, 200), at(0), k, &i, dt_q16);
  CHECK(i.accel_mm_s2_q16[0] == 0);
  CHECK(i.accel_mm_s2_q16[1] / 65536.0 == Approx(200).margin(0.5));
  // No error now: the integral alone holds the tilt (what a steady bias needs).
  CHECK(frac(leader::control(setpoint(0, 0), at(0), k, &i, dt_q16).roll) ==
        Approx(200 / full).margin(1e-3));
  // Anti-windup: never beyond pos_i_limit_mm_s2.
  for (int n = 0; n < 64; ++n)
    leader::control(setpoint(0, 200), at(0), k, &i, dt_q16);
  CHECK(i.accel_mm_s2_q16[1] / 65536.0 == Approx(300).margin(0.01));
  // Without an integral (nullptr) or with Ki = 0 the law is the PD one.
  CHECK(leader::control(setpoint(0, 200), at(0), k).roll.raw() == 0);
  ControlIntegral j;
  leader::control(setpoint(0, 200), at(0), control_scale(params({{ParamId::PosKiMmS3PerM, 0}})), &j,
                  dt_q16);
  CHECK(j.accel_mm_s2_q16[1] == 0);
  // While the tilt is at its limit the integral does not move.
  const Params sat = params({{ParamId::PosKpMmS2PerM, 10000},
                             {ParamId::PosKiMmS3PerM, 1000},
                             {ParamId::TiltLimitPct, 20}});
  ControlIntegral s;
  leader::control(setpoint(0, 2000), at(0), control_scale(sat), &s, dt_q16);
  CHECK(s.accel_mm_s2_q16[1] == 0);
}
