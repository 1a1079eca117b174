// Odometry against analytic paths: the AR.Drone sign conventions (yaw clockwise-positive,
// body x forward / y right) at yaw 0, +90 deg and -90 deg, a turn through +-pi
// (unwrapping), time from the drone's stamps (irregular intervals, clock wrap at 2^32 us),
// duplicates, gaps, and reset on mission start.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "tandem/leader/odometry.hpp"

using namespace tandem;
using namespace tandem::leader;

namespace {
constexpr double kPi = std::numbers::pi;

msg::NavState nav(uint32_t t_us, double yaw_rad, int vx, int vy, uint16_t seq = 0) {
  msg::NavState n;
  n.drone_time_us = Microseconds32::from_raw(t_us);
  n.navdata_seq = seq;
  // The proxy sends yaw wrapped into [-pi, pi).
  double y = std::remainder(yaw_rad, 2 * kPi);
  if (y >= kPi) y -= 2 * kPi;
  n.yaw_mrad = Milliradians16::from_raw(static_cast<int16_t>(std::lround(y * 1000)));
  n.vx_mm_s = MmPerS16::from_raw(static_cast<int16_t>(vx));
  n.vy_mm_s = MmPerS16::from_raw(static_cast<int16_t>(vy));
  n.altitude_mm = Millimetres16::from_raw(800);
  return n;
}

double xmm(const Odometry& o) {
  return o.x().raw() / 256.0;
}
double ymm(const Odometry& o) {
  return o.y().raw() / 256.0;
}
}  // namespace

TEST_CASE("odometry: body velocity rotated by the clockwise-positive yaw", "[odometry]") {
  struct Case {
    double yaw_deg;
    int vx, vy;
    double wx, wy;  // expected world velocity, mm/s
  };
  // World x/y = the leader's forward/right at reset (yaw 0 there).
  const Case cases[] = {
      {0, 500, 0, 500, 0},    {0, 0, 500, 0, 500},    // forward -> +x, right -> +y
      {90, 500, 0, 0, 500},   {90, 0, 500, -500, 0},  // facing +y: right is -x
      {-90, 500, 0, 0, -500}, {180, 500, 0, -500, 0}, {45, 1000, 0, 707.1, 707.1},
  };
  for (const Case& c : cases) {
    CAPTURE(c.yaw_deg, c.vx, c.vy);
    Odometry o;
    o.update(nav(1000000, 0, 0, 0, 1));
    o.reset();  // heading 0 is world x
    const double yaw = c.yaw_deg * kPi / 180;
    // 10 s at 15 Hz (66.667 ms, the demo navdata rate), already turned to `yaw`.
    uint32_t t = 1000000;
    o.update(nav(t, yaw, c.vx, c.vy, 2));  // sample at the new heading, no motion yet
    const double x0 = xmm(o), y0 = ymm(o);
    for (int k = 1; k <= 150; ++k)
      o.update(
          nav(t + static_cast<uint32_t>(k * 66667), yaw, c.vx, c.vy, static_cast<uint16_t>(2 + k)));
    const double secs = 150 * 0.066667;
    CHECK(xmm(o) - x0 == Approx(c.wx * secs).margin(2.0));
    CHECK(ymm(o) - y0 == Approx(c.wy * secs).margin(2.0));
    CHECK(o.vx().raw() == Approx(c.wx).margin(1.0));
    CHECK(o.vy().raw() == Approx(c.wy).margin(1.0));
  }
}

TEST_CASE("odometry: a circle flown forward with yaw rate, across +-pi", "[odometry]") {
  // Forward at v with yaw rate w from yaw0 = 170 deg: the world velocity is
  // v (cos psi, sin psi) (relative to the reset heading), so
  //   x = (v/w)(sin(psi - psi0)),  y = (v/w)(1 - cos(psi - psi0)).
  const double v = 600, w = 0.6, psi0 = 170 * kPi / 180;
  struct Rate {
    double hz;
    double tol_mm;
  };
  for (const Rate rate : {Rate{15, 6.0}, Rate{200, 1.0}}) {
    CAPTURE(rate.hz);
    Odometry o;
    const double dt = 1 / rate.hz;
    uint32_t t0 = 4294000000u;  // the drone clock wraps during the run
    o.update(nav(t0, psi0, static_cast<int>(v), 0, 0));
    o.reset();
    const int n = static_cast<int>(2 * kPi / w / dt);  // one full turn
    double worst = 0;
    for (int k = 1; k <= n; ++k) {
      const double tk = k * dt;
      const uint32_t t = t0 + static_cast<uint32_t>(std::lround(tk * 1e6));
      o.update(nav(t, psi0 + w * tk, static_cast<int>(v), 0, static_cast<uint16_t>(k)));
      // Quantisation of the 1 us stamps and 1 mrad yaw is inside the tolerance.
      const double ang = w * std::lround(tk * 1e6) * 1e-6;
      worst = std::max(
          worst, std::hypot(xmm(o) - v / w * std::sin(ang), ymm(o) - v / w * (1 - std::cos(ang))));
    }
    INFO("worst position error over one turn " << worst << " mm (radius " << v / w << " mm)");
    CHECK(worst <= rate.tol_mm);
    // The unwrapped yaw went once around, continuously through +-pi.
    CHECK(o.yaw_unwrapped() / 65536.0 == Approx(n * dt * w / (2 * kPi)).margin(0.002));
  }
}

TEST_CASE("odometry: time from stamps (jittered intervals), duplicates, gaps, reset",
          "[odometry]") {
  Odometry o;
  CHECK(o.update(nav(0, 0, 1000, 0, 0)) == 0);  // first sample: nothing to integrate
  // Irregular intervals: the integral follows the stamps exactly.
  const uint32_t dts[] = {10000, 80000, 33333, 66667, 5000, 120000};
  uint32_t t = 0;
  uint16_t seq = 0;
  for (uint32_t dt : dts) {
    t += dt;
    CHECK(o.update(nav(t, 0, 1000, 0, ++seq)) == dt);
  }
  CHECK(xmm(o) == Approx(t / 1000.0).margin(0.05));  // 1000 mm/s * t
  // The same packet twice: ignored.
  const double x = xmm(o);
  CHECK(o.update(nav(t, 0, 1000, 0, seq)) == 0);
  CHECK(xmm(o) == x);
  // A gap over 0.5 s re-bases without moving, then integration resumes.
  t += 800000;
  CHECK(o.update(nav(t, 0, 1000, 0, ++seq)) == 0);
  CHECK(xmm(o) == x);
  t += 100000;
  CHECK(o.update(nav(t, 0, 1000, 0, ++seq)) == 100000u);
  CHECK(xmm(o) == Approx(x + 100).margin(0.05));
  // Reset: origin here, the current heading becomes world x.
  o.update(nav(t += 10000, kPi / 2, 500, 0, ++seq));
  o.reset();
  CHECK(o.x().raw() == 0);
  CHECK(o.yaw().raw() == 0);
  for (int k = 0; k < 10; ++k)
    o.update(nav(t += 100000, kPi / 2, 500, 0, ++seq));
  CHECK(xmm(o) == Approx(500).margin(0.1));  // forward at the reset heading is +x
  CHECK(ymm(o) == Approx(0).margin(0.1));
  CHECK(o.altitude().raw() == 800);
}
