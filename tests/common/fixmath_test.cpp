// Integer maths against double. The bounds asserted here are the maximum errors
// documented in docs/protocol.md ("Fixed-point maths"); the test prints the measured
// max/mean so the table can be refreshed (ctest -V -R fixmath).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "tandem/fixmath.hpp"

using namespace tandem;

namespace {
constexpr double kPi = std::numbers::pi;
struct Err {
  double max = 0, sum = 0;
  long n = 0;
  void add(double e) {
    e = std::fabs(e);
    max = std::max(max, e);
    sum += e;
    ++n;
  }
  double mean() const { return n ? sum / n : 0; }
};
void report(const char* what, const Err& e, const char* unit) {
  std::printf("fixmath %-22s max %.3g %s, mean %.3g %s over %ld inputs\n", what, e.max, unit,
              e.mean(), unit, e.n);
}
double bam_to_rad(uint16_t raw) {
  return raw * 2 * kPi / 65536.0;
}
}  // namespace

TEST_CASE("sin and cos over every binary angle", "[fixmath]") {
  Err es, ec;
  for (uint32_t raw = 0; raw < 65536; ++raw) {
    const auto a = Angle16::from_raw(static_cast<uint16_t>(raw));
    es.add(sin(a).to_double() - std::sin(bam_to_rad(a.raw())));
    ec.add(cos(a).to_double() - std::cos(bam_to_rad(a.raw())));
  }
  report("sin (Q2.14)", es, "");
  report("cos (Q2.14)", ec, "");
  CHECK(es.max <= 6.2e-5);
  CHECK(ec.max <= 6.2e-5);
  CHECK(sin(Angle16::from_turns<1, 4>()).raw() == 16384);
}

TEST_CASE("atan2 over magnitudes from 1 to 2^31", "[fixmath]") {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> ang(-kPi, kPi), mag(0, 31);
  Err e;
  for (int i = 0; i < 300000; ++i) {
    const double r = std::pow(2.0, mag(rng));
    const double a = ang(rng);
    const auto x =
        static_cast<int32_t>(std::clamp(std::round(r * std::cos(a)), -2147483648.0, 2147483647.0));
    const auto y =
        static_cast<int32_t>(std::clamp(std::round(r * std::sin(a)), -2147483648.0, 2147483647.0));
    if (x == 0 && y == 0) continue;
    const double got = bam_to_rad(atan2(y, x).raw());
    e.add(
        std::remainder(got - std::atan2(static_cast<double>(y), static_cast<double>(x)), 2 * kPi));
  }
  report("atan2", e, "rad");
  CHECK(e.max <= 1.0e-4);
  CHECK(atan2(0, 0).raw() == 0);
  CHECK(atan2(INT32_MIN, INT32_MIN).raw() == 40960);  // -135 deg
}

TEST_CASE("integer square roots are exact floors", "[fixmath]") {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 200000; ++i) {
    const uint32_t v = static_cast<uint32_t>(rng()) >> (rng() % 32);
    const uint32_t r = isqrt32(v);
    REQUIRE(uint64_t{r} * r <= v);
    REQUIRE((uint64_t{r} + 1) * (uint64_t{r} + 1) > v);
    const uint64_t w = rng() >> (rng() % 64);
    const uint64_t q = isqrt64(w);
    REQUIRE(q * q <= w);
    REQUIRE((q == 0xFFFFFFFFu || (q + 1) * (q + 1) > w));  // (q+1)^2 would overflow 64 bits
  }
  CHECK(isqrt32(0xFFFFFFFFu) == 65535);
  CHECK(hypot_floor(-3, 4) == 5);
  CHECK(hypot_floor(INT32_MIN, INT32_MIN) == 3037000499u);
}

TEST_CASE("angle wrapping and mrad conversions", "[fixmath]") {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int32_t> big(INT32_MIN, INT32_MAX), small(-20000, 20000);
  Err wrap, to_mrad, from_mrad;
  for (int i = 0; i < 300000; ++i) {
    const int32_t v = (i % 2) ? big(rng) : small(rng);
    const int16_t w = wrap_mrad(v).raw();
    REQUIRE(w >= -3142);
    REQUIRE(w <= 3142);
    wrap.add(std::remainder(w - static_cast<double>(v), 2000 * kPi));
    const auto a = Angle16::from_mrad(v);
    from_mrad.add(1000 * std::remainder(bam_to_rad(a.raw()) - v / 1000.0, 2 * kPi));
    const auto b = Angle16::from_raw(static_cast<uint16_t>(rng()));
    to_mrad.add(std::remainder(b.to_mrad().raw() - 1000 * bam_to_rad(b.raw()), 2000 * kPi));
  }
  report("wrap_mrad", wrap, "mrad");
  report("Angle16::from_mrad", from_mrad, "mrad");
  report("Angle16::to_mrad", to_mrad, "mrad");
  CHECK(wrap.max <= 0.57);  // rounding to 1 mrad, plus 0.06 mrad at |v| near 2^31
  CHECK(from_mrad.max <= 0.1);
  CHECK(to_mrad.max <= 0.5 + 0.02);
  for (int32_t e : {INT32_MIN, INT32_MIN + 1, INT32_MAX, INT32_MAX - 1}) {
    const double want = std::remainder(static_cast<double>(e), 2000 * kPi);
    CHECK(std::fabs(wrap_mrad(e).raw() - want) <= 0.57);
    CHECK(std::fabs(1000 * std::remainder(bam_to_rad(Angle16::from_mrad(e).raw()) - e / 1000.0,
                                          2 * kPi)) <= 0.1);
  }
  CHECK(round_div<int32_t>(INT32_MAX, 2) == 1073741824);  // no overflow in the rounding
  CHECK(round_div<int32_t>(INT32_MIN, 2) == -1073741824);
  CHECK(round_div<int32_t>(-7, 2) == -4);
  CHECK(round_div<int32_t>(7, 2) == 4);
  CHECK(wrap_mrad(6283).raw() == 0);
  CHECK(wrap_mrad(-4712).raw() == 1571);
  CHECK(shortest_turn(Angle16::from_turns<-1, 8>(), Angle16::from_turns<1, 8>()) == 16384);
  CHECK(shortest_turn(Angle16::from_turns<3, 8>(), Angle16::from_turns<-3, 8>()) ==
        16384);  // across +-pi
}
