// Double-precision reference of the leader's figures, written from the formulas in
// docs/firmware.md (not from the fixed-point code): the motion profile, line, circle
// and figure-eight with their analytic derivatives.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem::leader::reference {

constexpr double kPi = std::numbers::pi;

struct Path {
  double s = 0, v = 0, a = 0;  // mm, mm/s, mm/s^2
};

// Rest-to-rest move of length u (mm) at speed v_max (mm/s), peak acceleration a_max.
struct Profile {
  double u, v, a, ta, tc;
  Profile(double length, double v_max, double a_max) : u(length), v(v_max), a(a_max) {
    if (kPi * v * v / (2 * a) > u) v = std::sqrt(2 * a * u / kPi);
    ta = kPi * v / (2 * a);
    tc = std::max(0.0, (u - v * ta) / v);
  }
  double duration() const { return 2 * ta + tc; }
  Path ramp(double tau) const {
    const double x = tau / ta;
    return {v * ta / 2 * (x - std::sin(kPi * x) / kPi), v / 2 * (1 - std::cos(kPi * x)),
            a * std::sin(kPi * x)};
  }
  Path at(double t) const {
    if (t <= 0) return {};
    if (t >= duration()) return {u, 0, 0};
    if (t < ta) return ramp(t);
    if (t < ta + tc) return {v * ta / 2 + v * (t - ta), v, 0};
    Path p = ramp(duration() - t);
    return {u - p.s, p.v, -p.a};
  }
};

struct Point {
  double x = 0, y = 0, vx = 0, vy = 0, ax = 0, ay = 0, yaw = 0, yaw_rate = 0;
};

// Line along y, `cycles` out-and-back cycles of length l.
inline Point line(double t, double l, int cycles, double v, double a) {
  const Profile p(l, v, a);
  const double pass = p.duration();
  Point q;
  if (t >= 2 * cycles * pass) return q;
  const int k = static_cast<int>(t / pass);
  const Path s = p.at(t - k * pass);
  const bool out = k % 2 == 0;
  q.y = out ? s.s : l - s.s;
  q.vy = out ? s.v : -s.v;
  q.ay = out ? s.a : -s.a;
  return q;
}

// Circle of diameter d, centre (-d/2, 0), yaw radial outward.
inline Point circle(double t, double d, int rounds, double v, double a) {
  const double r = d / 2;
  const Profile p(rounds * kPi * d, v, a);
  const Path s = p.at(t);
  const double th = s.s / r;
  Point q;
  q.x = r * (std::cos(th) - 1);
  q.y = r * std::sin(th);
  q.vx = -s.v * std::sin(th);
  q.vy = s.v * std::cos(th);
  const double c = s.v * s.v / r;
  q.ax = -s.a * std::sin(th) - c * std::cos(th);
  q.ay = s.a * std::cos(th) - c * std::sin(th);
  q.yaw = th;
  q.yaw_rate = s.v / r;
  return q;
}

// Gerono lemniscate: length w along y, width h along x. The phase advances along
// u = r phi with r = sqrt((w/2)^2 + h^2), 2r rounded down to whole mm (the firmware's
// documented choice: it keeps the lap length exact in 32-bit integers).
inline Point eight(double t, double w, double h, int rounds, double v, double a) {
  const double r = std::floor(std::sqrt(w * w + 4 * h * h)) / 2;
  const Profile p(rounds * 2 * kPi * r, v, a);
  const Path u = p.at(t);
  const double ph = u.s / r, dph = u.v / r, ddph = u.a / r;
  Point q;
  q.y = w / 2 * std::sin(ph);
  q.x = h / 2 * std::sin(2 * ph);
  q.vy = w / 2 * std::cos(ph) * dph;
  q.vx = h * std::cos(2 * ph) * dph;
  q.ay = w / 2 * (-std::sin(ph) * dph * dph + std::cos(ph) * ddph);
  q.ax = h * (-2 * std::sin(2 * ph) * dph * dph + std::cos(2 * ph) * ddph);
  return q;
}

}  // namespace tandem::leader::reference
