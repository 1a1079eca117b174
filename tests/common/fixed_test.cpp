// Fixed-point arithmetic: rounding, saturation, conversions, against exact references.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>

#include "tandem/fixed.hpp"
#include "tandem/units.hpp"

using namespace tandem;
using Q15 = CmdFraction;
using Q16_16 = Fixed<int32_t, 16, unit::FractionOfMax>;

namespace {
// Exact reference: round-to-nearest, ties away from zero, then clamp.
int64_t ref_round(long double v) {
  return static_cast<int64_t>(v < 0 ? -std::floor(-v + 0.5L) : std::floor(v + 0.5L));
}
template <typename T>
int64_t ref_clamp(int64_t v) {
  return std::clamp<int64_t>(v, IntTraits<typename T::RepType>::min,
                             IntTraits<typename T::RepType>::max);
}
}  // namespace

TEST_CASE("constants are exact and range-checked at compile time", "[fixed]") {
  static_assert(Q15::from_ratio<-4, 5>().raw() == -26214, "-0.8 in Q1.15");
  static_assert(Q15::from_ratio<1, 2>().raw() == 16384, "0.5 in Q1.15");
  static_assert(MillimetresQ8::from_ratio<1500>().raw() == 1500 * 256, "1.5 m in Q23.8 mm");
  static_assert(Millimetres16::from_int(40000).raw() == INT16_MAX, "from_int saturates");
  static_assert(Q15::from_double(-2.0).raw() == INT16_MIN, "from_double saturates");
  static_assert(Q15::from_double(0.25).raw() == 8192, "from_double rounds");
  // Q15::from_ratio<1>() does not compile: 1.0 is outside Q1.15 (tested by the build, see docs).
  CHECK(Q15::from_double(NAN).raw() == 0);
}

TEST_CASE("add, subtract and negate saturate instead of overflowing", "[fixed]") {
  CHECK((Q15::max() + Q15::epsilon()).raw() == INT16_MAX);
  CHECK((Q15::min() - Q15::epsilon()).raw() == INT16_MIN);
  CHECK((-Q15::min()).raw() == INT16_MAX);
  CHECK((Millimetres32::max() + Millimetres32::max()).raw() == INT32_MAX);
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> d(INT16_MIN, INT16_MAX);
  for (int i = 0; i < 100000; ++i) {
    const auto a = Q15::from_raw(static_cast<int16_t>(d(rng)));
    const auto b = Q15::from_raw(static_cast<int16_t>(d(rng)));
    REQUIRE((a + b).raw() == ref_clamp<Q15>(int64_t{a.raw()} + b.raw()));
    REQUIRE((a - b).raw() == ref_clamp<Q15>(int64_t{a.raw()} - b.raw()));
  }
}

TEST_CASE("mul rounds to nearest (ties away from zero) and saturates", "[fixed]") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int32_t> d16(INT16_MIN, INT16_MAX);
  std::uniform_int_distribution<int32_t> d32(INT32_MIN, INT32_MAX);
  for (int i = 0; i < 100000; ++i) {
    const auto a = Q15::from_raw(static_cast<int16_t>(d16(rng)));
    const auto b = Q15::from_raw(static_cast<int16_t>(d16(rng)));
    const long double exact = static_cast<long double>(a.raw()) * b.raw() / 32768.0L;
    REQUIRE(mul<Q15>(a, b).raw() == ref_clamp<Q15>(ref_round(exact)));
    // Mixed formats and units: Q23.8 mm times a Q7.8 gain into Q23.8 mm.
    const auto p = MillimetresQ8::from_raw(d32(rng));
    const auto g = Gain16::from_raw(static_cast<int16_t>(d16(rng)));
    const long double e2 = static_cast<long double>(p.raw()) * g.raw() / 256.0L;
    REQUIRE(mul<MillimetresQ8>(p, g).raw() == ref_clamp<MillimetresQ8>(ref_round(e2)));
    // Result with more fraction bits than the inputs (left shift path).
    const auto m = Millimetres16::from_raw(static_cast<int16_t>(d16(rng)));
    const auto u = Fixed<int16_t, 0, unit::None>::from_raw(static_cast<int16_t>(d16(rng)));
    REQUIRE(mul<MillimetresQ8>(m, u).raw() ==
            ref_clamp<MillimetresQ8>(int64_t{m.raw()} * u.raw() * 256));
  }
  CHECK(mul<Q15>(Q15::min(), Q15::min()).raw() == INT16_MAX);  // (-1)(-1) = 1 saturates
}

TEST_CASE("div rounds, saturates and defines division by zero", "[fixed]") {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int32_t> d16(INT16_MIN, INT16_MAX);
  for (int i = 0; i < 100000; ++i) {
    const auto a = Q15::from_raw(static_cast<int16_t>(d16(rng)));
    const auto b = Q15::from_raw(static_cast<int16_t>(d16(rng)));
    if (b.raw() == 0) continue;
    const long double exact = static_cast<long double>(a.raw()) / b.raw();
    REQUIRE(div<Q16_16>(a, b).raw() == ref_clamp<Q16_16>(ref_round(exact * 65536.0L)));
    REQUIRE(div<Q15>(a, b).raw() == ref_clamp<Q15>(ref_round(exact * 32768.0L)));
  }
  CHECK(div<Q15>(Q15::from_ratio<1, 2>(), Q15()).raw() == INT16_MAX);
  CHECK(div<Q15>(Q15::from_ratio<-1, 2>(), Q15()).raw() == INT16_MIN);
  CHECK(div<Q15>(Q15(), Q15()).raw() == 0);
}

TEST_CASE("convert, widen and unit_cast", "[fixed]") {
  using Q7 = Fixed<int8_t, 7, unit::FractionOfMax>;
  CHECK(convert<Q7>(Q15::from_raw(128)).raw() == 1);  // 128/256 = 0.5 step: tie away from zero
  CHECK(convert<Q7>(Q15::from_raw(-128)).raw() == -1);
  CHECK(convert<Q7>(Q15::from_raw(127)).raw() == 0);
  CHECK(convert<Millimetres16>(MillimetresQ8::from_raw(1000 * 256 + 128)).raw() == 1001);
  CHECK(convert<Millimetres16>(MillimetresQ8::from_int(1000000)).raw() == INT16_MAX);
  CHECK(widen<Q16_16>(Q15::min()).raw() == -65536);
  CHECK(widen<MillimetresQ8>(Millimetres16::from_raw(-5)).raw() == -5 * 256);
  CHECK(unit_cast<Q15>(Fixed<int16_t, 15, unit::None>::from_raw(123)).raw() == 123);
  CHECK(MillimetresQ8::from_raw(-384).round_to_int() == -2);  // -1.5 -> -2
  CHECK(MillimetresQ8::from_raw(383).round_to_int() == 1);
  CHECK(abs(Q15::min()).raw() == INT16_MAX);
}
