// The trajectory math (firmware-leader/core): the motion profile and every figure,
// sampled at 200 Hz and compared with the double-precision reference
// (reference_figures.hpp): continuity of position and velocity, speed and acceleration
// bounds, line length and reversals, circle radius / lap time / yaw perpendicular to
// the circumference, figure-eight closure, waypoints; and the fixed-point error bounds:
//   position <= 0.4 mm, yaw <= 0.2 mrad,
//   velocity <= 3 mm/s + A^2 h^2 / (3 V),  acceleration <= 25 mm/s^2 + 2 A^2 h / (3 V),
//   yaw rate <= 3 mrad/s (+ the velocity term / R)
// Sources: Q14 sin/cos (1e-4) and 1/65536-turn angles (0.1 mm each at 1 m), Q8 mm, and
// the central differences over h = 1/8 s. Where a move starts or stops, and at line
// reversals, the jerk steps (position ~ (A^2/3V)|t|^3): there the differences lag by
// the second terms (at the paper's 500 mm/s, 400 mm/s^2: 1.7 mm/s and 27 mm/s^2).
// The motion profile alone: path length <= 0.15 mm (Q14 sine in x - sin(pi x)/pi, which
// also leaves it monotonic only to 0.05 mm near the start of a ramp).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "reference_figures.hpp"
#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"
#include "tandem/leader/trajectory.hpp"
#include "tandem/test/waypoints.hpp"
#include "test_params.hpp"

using namespace tandem;
using namespace tandem::leader;
namespace ref = tandem::leader::reference;
using leader::test::params;
using Shape = msg::TrajectoryShape;

namespace {

constexpr double kPosTol = 0.4, kVelTol = 3.0, kAccTol = 25.0, kYawTol = 0.2, kYawRateTol = 3.0;
constexpr uint32_t kStepUs = 5000;  // 200 Hz sampling
constexpr double kH = Trajectory::kDiffUs * 1e-6;

struct Tol {
  double v, a;  // velocity (mm/s) and acceleration (mm/s^2) bounds for speed V, accel A
};
Tol tolerance(double v, double a) {
  return {kVelTol + a * a * kH * kH / (3 * v), kAccTol + 2 * a * a * kH / (3 * v)};
}

struct Sample {
  double t, x, y, vx, vy, ax, ay, yaw, yaw_rate, alt;
  int rep;
  bool done;
};

Sample sample(const Trajectory& tr, uint32_t t_us) {
  const Setpoint s = tr.at(t_us);
  return {t_us * 1e-6,
          s.x.raw() / 256.0,
          s.y.raw() / 256.0,
          static_cast<double>(s.vx.raw()),
          static_cast<double>(s.vy.raw()),
          static_cast<double>(s.ax.raw()),
          static_cast<double>(s.ay.raw()),
          s.yaw.signed_raw() * 2 * ref::kPi / 65536 * 1000,
          static_cast<double>(s.yaw_rate.raw()),
          static_cast<double>(s.alt.raw()),
          s.repetition,
          s.done};
}

std::vector<Sample> run(const Trajectory& tr, uint32_t extra_us = 1000000) {
  std::vector<Sample> out;
  for (uint32_t t = 0; t <= tr.duration_us() + extra_us; t += kStepUs)
    out.push_back(sample(tr, t));
  return out;
}

double wrap_mrad(double a) {
  return std::remainder(a, 2000 * ref::kPi);
}

// Position and velocity are continuous: between samples dt apart they change by at most
// what the (bounded) velocity and acceleration allow, plus rounding.
void check_continuity(const std::vector<Sample>& s, double v_max, double a_max) {
  const double dt = kStepUs * 1e-6;
  double worst_jump = 0, worst_vjump = 0;
  for (size_t i = 1; i < s.size(); ++i) {
    const double dp = std::hypot(s[i].x - s[i - 1].x, s[i].y - s[i - 1].y);
    const double dv = std::hypot(s[i].vx - s[i - 1].vx, s[i].vy - s[i - 1].vy);
    worst_jump = std::max(worst_jump, dp - v_max * dt);
    worst_vjump = std::max(worst_vjump, dv - a_max * dt);
  }
  INFO("position step beyond v_max*dt " << worst_jump << " mm; velocity step beyond a_max*dt "
                                        << worst_vjump << " mm/s");
  // No jumps: nothing beyond the motion itself and the position rounding (Q14 trig).
  CHECK(worst_jump <= kPosTol);
  CHECK(worst_vjump <= 2.0);
}

template <typename Ref>
void check_against_reference(const std::vector<Sample>& s, Ref reference, bool check_yaw, Tol tol,
                             double radius = 1e9) {
  double ep = 0, ev = 0, ea = 0, ey = 0, eyr = 0;
  for (const Sample& q : s) {
    const ref::Point r = reference(q.t);
    ep = std::max(ep, std::hypot(q.x - r.x, q.y - r.y));
    ev = std::max(ev, std::hypot(q.vx - r.vx, q.vy - r.vy));
    ea = std::max(ea, std::hypot(q.ax - r.ax, q.ay - r.ay));
    if (check_yaw) {
      ey = std::max(ey, std::fabs(wrap_mrad(q.yaw - r.yaw * 1000)));
      eyr = std::max(eyr, std::fabs(q.yaw_rate - r.yaw_rate * 1000));
    }
  }
  INFO("max error vs double: position " << ep << " mm, velocity " << ev << " mm/s, acceleration "
                                        << ea << " mm/s^2, yaw " << ey << " mrad, yaw rate " << eyr
                                        << " mrad/s");
  CHECK(ep <= kPosTol);
  CHECK(ev <= tol.v);
  CHECK(ea <= tol.a);
  CHECK(ey <= kYawTol);
  CHECK(eyr <= kYawRateTol + tol.v / radius * 1000);
}

double peak_speed(const std::vector<Sample>& s) {
  double m = 0;
  for (const Sample& q : s)
    m = std::max(m, std::hypot(q.vx, q.vy));
  return m;
}
double peak_accel(const std::vector<Sample>& s) {
  double m = 0;
  for (const Sample& q : s)
    m = std::max(m, std::hypot(q.ax, q.ay));
  return m;
}

}  // namespace

TEST_CASE("motion profile: rest to rest, bounded speed and acceleration, exact length",
          "[trajectory][profile]") {
  struct Case {
    uint32_t length_mm;
    uint16_t v, a;
  };
  const Case cases[] = {{1500, 500, 400},    {31416, 500, 400}, {300, 500, 400},
                        {10000, 2000, 2000}, {100, 50, 50},     {5, 1000, 300}};
  for (const Case& c : cases) {
    CAPTURE(c.length_mm, c.v, c.a);
    MotionProfile m;
    REQUIRE(m.plan(c.length_mm << 8, c.v, c.a));
    const ref::Profile r(c.length_mm, c.v, c.a);
    CHECK(m.peak_speed_mm_s() <= c.v);
    CHECK(m.peak_accel_mm_s2() <= c.a);
    CHECK(m.peak_speed_mm_s() == Approx(r.v).margin(1.0));
    // Lowered speeds are whole mm/s (the duration of a very short move then differs by up
    // to 1 mm/s in V: 0.1 % at 30 mm/s).
    CHECK(m.duration_us() * 1e-6 ==
          Approx(r.duration()).epsilon(r.v < c.v ? 2e-3 : 1e-4).margin(2e-5));
    CHECK(m.length_q8() / 256.0 == Approx(c.length_mm).margin(0.01));
    CHECK(m.at(0) == 0);
    CHECK(m.at(m.duration_us()) == m.length_q8());
    uint32_t prev = 0;
    double err = 0;
    for (uint32_t t = 0; t <= m.duration_us(); t += 1000) {
      const uint32_t s = m.at(t);
      CHECK(s / 256.0 >= prev / 256.0 - 0.05);  // monotonic to 0.05 mm (Q14 sine near x = 0)
      prev = s;
      err = std::max(err, std::fabs(s / 256.0 - r.at(t * 1e-6).s));
    }
    INFO("max |s - s_ref| " << err << " mm");
    CHECK(err <= 0.15);
  }
  MotionProfile m;
  CHECK_FALSE(m.plan(1000 << 8, 0, 400));
  CHECK_FALSE(m.plan(1000 << 8, 500, 0));
  CHECK_FALSE(m.plan(1000 << 8, MotionProfile::kMaxSpeedMmS + 1, 400));
  REQUIRE(m.plan(0, 500, 400));
  CHECK(m.duration_us() == 0);
}

TEST_CASE("line: length L, 2N passes, 2N-1 reversals, smooth and bounded", "[trajectory][line]") {
  struct Case {
    int l, n, v, a;
  };
  const Case cases[] = {{1500, 6, 500, 400}, {1500, 2, 1000, 1000}, {400, 3, 800, 300}};
  for (const Case& c : cases) {
    CAPTURE(c.l, c.n, c.v, c.a);
    Trajectory tr;
    REQUIRE(tr.plan(params({{ParamId::Shape, 1},
                            {ParamId::LineLengthMm, c.l},
                            {ParamId::LineCycles, c.n},
                            {ParamId::SpeedMmS, c.v},
                            {ParamId::AccelMmS2, c.a}}),
                    nullptr) == PlanResult::Ok);
    const ref::Profile pass(c.l, c.v, c.a);
    CHECK(tr.duration_us() * 1e-6 == Approx(2 * c.n * pass.duration()).epsilon(1e-4));
    const auto s = run(tr);
    double y_max = 0, x_max = 0;
    int reversals = 0, sign = 0;
    for (const Sample& q : s) {
      y_max = std::max(y_max, q.y);
      x_max = std::max(x_max, std::fabs(q.x));
      const int sg = q.vy > 5 ? 1 : q.vy < -5 ? -1 : 0;  // hysteresis around rest
      if (sg != 0 && sign != 0 && sg != sign) ++reversals;
      if (sg != 0) sign = sg;
      CHECK(q.yaw == 0);
    }
    CHECK(y_max == Approx(c.l).margin(0.05));
    CHECK(x_max == 0);
    CHECK(reversals == 2 * c.n - 1);
    CHECK(s.back().y == 0);
    CHECK(s.back().vy == 0);
    CHECK(s.back().done);
    CHECK(s.front().y == 0);
    CHECK(peak_speed(s) <= c.v + 1.0);
    CHECK(peak_accel(s) <= c.a + tolerance(c.v, c.a).a);
    const Tol tol = tolerance(c.v, c.a);
    check_continuity(s, c.v + 1.0, c.a + tol.a);
    check_against_reference(
        s, [&](double t) { return ref::line(t, c.l, c.n, c.v, c.a); }, false, tol);
  }
}

TEST_CASE("circle: radius, lap time, yaw perpendicular to the circumference, closure",
          "[trajectory][circle]") {
  struct Case {
    int d, n, v, a;
  };
  const Case cases[] = {{2000, 5, 500, 400}, {1000, 2, 300, 200}, {4000, 1, 1200, 800}};
  for (const Case& c : cases) {
    CAPTURE(c.d, c.n, c.v, c.a);
    Trajectory tr;
    REQUIRE(tr.plan(params({{ParamId::Shape, 2},
                            {ParamId::CircleDiameterMm, c.d},
                            {ParamId::CircleRounds, c.n},
                            {ParamId::SpeedMmS, c.v},
                            {ParamId::AccelMmS2, c.a}}),
                    nullptr) == PlanResult::Ok);
    const double r = c.d / 2.0;
    const auto s = run(tr);
    double radius_err = 0, perp = 0, facing = 0;
    int last_rep = 0;
    std::vector<double> lap_starts;
    for (size_t i = 0; i < s.size(); ++i) {
      const Sample& q = s[i];
      radius_err = std::max(radius_err, std::fabs(std::hypot(q.x + r, q.y) - r));
      const double yaw = q.yaw / 1000;
      const double speed = std::hypot(q.vx, q.vy);
      // x axis (cos yaw, sin yaw) perpendicular to the velocity (the tangent) ...
      if (speed > c.v / 2.0)
        perp = std::max(perp, std::fabs(std::cos(yaw) * q.vx + std::sin(yaw) * q.vy) / speed);
      // ... and pointing away from the centre: the pattern on the back faces it.
      facing = std::max(facing, std::fabs(std::cos(yaw) * (q.x + r) + std::sin(yaw) * q.y - r));
      if (q.rep != last_rep) {
        CHECK(q.rep == last_rep + 1);
        lap_starts.push_back(q.t);
        last_rep = q.rep;
      }
    }
    INFO("radius error " << radius_err << " mm, |x.v|/|v| " << perp << ", facing error " << facing
                         << " mm");
    CHECK(radius_err <= kPosTol);
    // The differences' velocity direction lags the tangent by A h^2 / (2 R) while the speed
    // changes (3 mrad at the paper's figure), plus 1.5 mm/s of velocity noise at >= V/2.
    CHECK(perp <= c.a * kH * kH / (2 * r) + 3.0 / c.v);
    CHECK(facing <= kPosTol);
    CHECK(last_rep == c.n - 1);
    // Laps flown entirely at cruise speed take 2 pi R / v.
    const ref::Profile prof(c.n * ref::kPi * c.d, c.v, c.a);
    for (size_t k = 1; k < lap_starts.size(); ++k) {
      if (lap_starts[k - 1] > prof.ta && lap_starts[k] < prof.ta + prof.tc)
        CHECK(lap_starts[k] - lap_starts[k - 1] == Approx(ref::kPi * c.d / c.v).margin(0.006));
    }
    CHECK(std::hypot(s.back().x, s.back().y) <= 0.3);  // back at the start, at rest
    CHECK(s.back().vx == 0);
    CHECK(s.back().vy == 0);
    const double a_bound = std::hypot(c.a, static_cast<double>(c.v) * c.v / r);
    CHECK(peak_speed(s) <= c.v + 1.0);
    const Tol tol = tolerance(c.v, c.a);
    CHECK(peak_accel(s) <= a_bound + tol.a);
    check_continuity(s, c.v + 1.0, a_bound + tol.a);
    check_against_reference(
        s, [&](double t) { return ref::circle(t, c.d, c.n, c.v, c.a); }, true, tol, r);
  }
}

TEST_CASE("figure-eight: closes at the origin every lap, bounded, continuous",
          "[trajectory][eight]") {
  struct Case {
    int w, h, n, v, a;
  };
  const Case cases[] = {{2000, 1000, 3, 500, 400}, {3000, 500, 1, 800, 600}};
  for (const Case& c : cases) {
    CAPTURE(c.w, c.h, c.n, c.v, c.a);
    Trajectory tr;
    REQUIRE(tr.plan(params({{ParamId::Shape, 3},
                            {ParamId::EightLengthMm, c.w},
                            {ParamId::EightWidthMm, c.h},
                            {ParamId::EightRounds, c.n},
                            {ParamId::SpeedMmS, c.v},
                            {ParamId::AccelMmS2, c.a}}),
                    nullptr) == PlanResult::Ok);
    const auto s = run(tr);
    double y_max = 0, x_max = 0;
    int last_rep = 0;
    for (size_t i = 1; i < s.size(); ++i) {
      y_max = std::max(y_max, std::fabs(s[i].y));
      x_max = std::max(x_max, std::fabs(s[i].x));
      if (s[i].rep != last_rep) {
        // A lap boundary: back at the origin.
        CHECK(std::hypot(s[i].x, s[i].y) <= c.v * kStepUs * 1e-6 + 0.3);
        last_rep = s[i].rep;
      }
    }
    CHECK(last_rep == c.n - 1);
    CHECK(y_max == Approx(c.w / 2.0).margin(0.5));
    CHECK(x_max == Approx(c.h / 2.0).margin(0.5));
    CHECK(std::hypot(s.back().x, s.back().y) <= 0.3);
    CHECK(s.back().vx == 0);
    CHECK(s.back().vy == 0);
    // |dp/dphi| <= r, so the speed never exceeds the profile's; the acceleration is at
    // most r phi'' + r_max'' phi'^2 with |d2p/dphi2| <= sqrt((W/2)^2 + (2H)^2).
    const double r = std::hypot(c.w / 2.0, c.h);
    const double a_bound = c.a + std::hypot(c.w / 2.0, 2.0 * c.h) * (c.v / r) * (c.v / r);
    CHECK(peak_speed(s) <= c.v + 1.0);
    const Tol tol = tolerance(c.v, c.a);
    CHECK(peak_accel(s) <= a_bound + tol.a);
    check_continuity(s, c.v + 1.0, a_bound + tol.a);
    check_against_reference(
        s, [&](double t) { return ref::eight(t, c.w, c.h, c.n, c.v, c.a); }, true, tol);
  }
}

TEST_CASE("hover holds the origin at the flight height for hover_time_s", "[trajectory]") {
  Trajectory tr;
  REQUIRE(
      tr.plan(params({{ParamId::Shape, 0}, {ParamId::HoverTimeS, 7}, {ParamId::AltitudeMm, 1200}}),
              nullptr) == PlanResult::Ok);
  CHECK(tr.duration_us() == 7000000u);
  for (const Sample& q : run(tr)) {
    CHECK(q.x == 0);
    CHECK(q.y == 0);
    CHECK(q.vx == 0);
    CHECK(q.alt == 1200);
  }
  CHECK_FALSE(tr.at(6999999).done);
  CHECK(tr.at(7000000).done);
}

TEST_CASE("waypoints: rest-to-rest segments through every point, holds, speeds",
          "[trajectory][waypoints]") {
  WaypointList list;
  const std::vector<tandem::test::WaypointSpec> wps = {
      {1000, 0, 1000, 0, 400, 500}, {1000, 1000, 1500, 1571, 0, 0}, {0, 0, 1000, -3000, 800, 1000}};
  for (const msg::Waypoint& w : tandem::test::waypoint_list(wps))
    REQUIRE(list.accept(w) == msg::AckStatus::Ok);
  REQUIRE(list.complete());
  Trajectory tr;
  Params p = params({{ParamId::Shape, 4},
                     {ParamId::SpeedMmS, 600},
                     {ParamId::AccelMmS2, 500},
                     {ParamId::AltitudeMm, 1000}});
  REQUIRE(tr.plan(p, &list) == PlanResult::Ok);
  // Durations from the reference profiles: segment lengths 1000, hypot(1000, 500), and
  // hypot(1000, 1000, 500); speeds 400, the parameter's 600, 800.
  const double lengths[] = {1000, std::hypot(1000.0, 500.0),
                            std::sqrt(1000.0 * 1000 * 2 + 500.0 * 500)};
  const double speeds[] = {400, 600, 800};
  double t_end = 0;
  for (int i = 0; i < 3; ++i)
    t_end += ref::Profile(lengths[i], speeds[i], 500).duration() + wps[i].hold_ms * 1e-3;
  CHECK(tr.duration_us() * 1e-6 == Approx(t_end).epsilon(1e-4));
  const auto s = run(tr);
  check_continuity(s, 800 + 1.0, 500 + tolerance(400, 500).a);
  // Each segment ends on its waypoint; the speed stays within the segment's.
  double t0 = 0;
  for (int i = 0; i < 3; ++i) {
    const double t1 = t0 + ref::Profile(lengths[i], speeds[i], 500).duration();
    // 20 ms before the end of the move: braking, within 0.01 mm of the waypoint.
    const Sample at = sample(tr, static_cast<uint32_t>((t1 - 0.02) * 1e6));
    CHECK(at.x == Approx(wps[i].x_mm).margin(2.0));
    CHECK(at.y == Approx(wps[i].y_mm).margin(2.0));
    CHECK(at.alt == Approx(wps[i].alt_mm).margin(2.0));
    CHECK(wrap_mrad(at.yaw - wps[i].yaw_mrad) == Approx(0).margin(1.0));
    CHECK(at.rep == i);
    for (const Sample& q : s) {
      if (q.t > t0 + 0.2 && q.t < t1 - 0.2) CHECK(std::hypot(q.vx, q.vy) <= speeds[i] * 1.01 + 1);
    }
    t0 = t1 + wps[i].hold_ms * 1e-3;
  }
  CHECK(s.back().x == Approx(0).margin(0.5));
  CHECK(s.back().done);
}

TEST_CASE("waypoint uploads: order, count, ranges", "[trajectory][waypoints]") {
  WaypointList list;
  msg::Waypoint w;
  w.alt_mm = Millimetres16::from_raw(1000);
  w.count = 2;
  w.index = 1;
  CHECK(list.accept(w) == msg::AckStatus::Rejected);  // must start at 0
  w.index = 0;
  CHECK(list.accept(w) == msg::AckStatus::Ok);
  CHECK_FALSE(list.complete());
  w.index = 0;
  w.count = WaypointList::kCapacity + 1;
  CHECK(list.accept(w) == msg::AckStatus::OutOfRange);
  w.count = 2;
  w.alt_mm = Millimetres16::from_raw(100);  // below the minimum height
  CHECK(list.accept(w) == msg::AckStatus::OutOfRange);
  w.alt_mm = Millimetres16::from_raw(1000);
  w.x_mm = Millimetres16::from_raw(20000);
  CHECK(list.accept(w) == msg::AckStatus::OutOfRange);
  w.x_mm = Millimetres16::from_raw(0);
  CHECK(list.accept(w) == msg::AckStatus::Ok);
  w.index = 1;
  CHECK(list.accept(w) == msg::AckStatus::Ok);
  CHECK(list.complete());
  Trajectory tr;
  CHECK(tr.plan(params({{ParamId::Shape, 4}}), nullptr) == PlanResult::NoWaypoints);
  WaypointList empty;
  CHECK(tr.plan(params({{ParamId::Shape, 4}}), &empty) == PlanResult::NoWaypoints);
}

TEST_CASE("figures that would run past 2^31 us are refused", "[trajectory]") {
  Trajectory tr;
  CHECK(tr.plan(params({{ParamId::Shape, 2},
                        {ParamId::CircleDiameterMm, 10000},
                        {ParamId::CircleRounds, 50},
                        {ParamId::SpeedMmS, 50}}),
                nullptr) == PlanResult::TooLong);
  CHECK(tr.plan(params({{ParamId::Shape, 1},
                        {ParamId::LineLengthMm, 10000},
                        {ParamId::LineCycles, 50},
                        {ParamId::SpeedMmS, 50}}),
                nullptr) == PlanResult::TooLong);
}

TEST_CASE("sin_q14 and cos_q14 against double: max error 8.7e-5", "[trajectory][angles]") {
  double worst = 0;
  for (uint32_t r = 0; r < 65536; ++r) {
    const Angle16 a = Angle16::from_raw(static_cast<uint16_t>(r));
    const double x = r * 2 * ref::kPi / 65536;
    worst = std::max(worst, std::fabs(sin_q14(a) / 16384.0 - std::sin(x)));
    worst = std::max(worst, std::fabs(cos_q14(a) / 16384.0 - std::cos(x)));
  }
  INFO("max error " << worst);
  CHECK(worst <= 8.8e-5);
  CHECK(sin_q14(Angle16::from_turns<1, 4>()) == 16384);
  CHECK(sin_q14(Angle16::from_turns<-1, 4>()) == -16384);
  CHECK(cos_q14(Angle16()) == 16384);
  CHECK(sin_q14(Angle16()) == 0);
}

TEST_CASE("the quarter-sine table is what its comment says", "[trajectory][angles]") {
  const int16_t* t = quarter_sine_table();
  for (int i = 0; i <= 64; ++i) {
    const double s = std::sin(i * ref::kPi / 128);
    CHECK(t[i] == std::lround(16384 * s + (i > 0 && i < 64 ? 0.6 * s : 0)));
  }
  CHECK(t[65] == 16384);
}

TEST_CASE("angle conversions: mrad to binary angle and back, shortest turns", "[angles]") {
  double within_turn = 0, any = 0, to_mrad = 0;
  for (int32_t m = -32768; m <= 32767; ++m) {
    const Angle16 a = angle_from_mrad(static_cast<int16_t>(m));
    const double e =
        std::fabs(std::remainder(a.raw() * 2 * ref::kPi / 65536 - m / 1000.0, 2 * ref::kPi));
    any = std::max(any, e);
    if (m >= -6283 && m <= 6283) within_turn = std::max(within_turn, e);
  }
  for (int32_t s = -32768; s <= 32768; ++s)
    to_mrad = std::max(to_mrad, std::fabs(steps_to_mrad(s) - s * 2000 * ref::kPi / 65536));
  INFO("angle_from_mrad max error " << within_turn << " / " << any << " rad, steps_to_mrad "
                                    << to_mrad << " mrad");
  CHECK(within_turn <= 1e-4);  // within one turn: half a 0.096 mrad step
  CHECK(any <= 1e-3);          // each 6283 mrad reduction is 0.19 mrad short of a turn
  CHECK(to_mrad <= 0.6);       // rounding to 1 mrad plus 3e-5 relative
  CHECK(shortest_turn(Angle16::from_turns<-1, 8>(), Angle16::from_turns<1, 8>()) == 16384);
  CHECK(shortest_turn(Angle16::from_turns<3, 8>(), Angle16::from_turns<-3, 8>()) == 16384);
}

TEST_CASE("isqrt32 is the exact floor of the square root", "[angles]") {
  uint32_t s = 99;
  for (int i = 0; i < 200000; ++i) {
    s = s * 1664525u + 1013904223u;
    const uint32_t v = s >> (s % 32);
    const uint64_t r = isqrt32(v);
    REQUIRE(r * r <= v);
    REQUIRE((r + 1) * (r + 1) > v);
  }
  CHECK(isqrt32(0xFFFFFFFFu) == 65535);
  CHECK(isqrt32(0) == 0);
}
