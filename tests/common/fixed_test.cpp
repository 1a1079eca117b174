// Fixed-point value types: constants, saturating add/subtract, rounding to integers,
// against exact references.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>

#include "tandem/fixed.hpp"
#include "tandem/units.hpp"

using namespace tandem;
using Q15 = CmdFraction;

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

TEST_CASE("round_to_int rounds to nearest, ties away from zero", "[fixed]") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int32_t> d(INT32_MIN, INT32_MAX);
  for (int i = 0; i < 100000; ++i) {
    const auto p = MillimetresQ8::from_raw(d(rng));
    REQUIRE(p.round_to_int() == ref_round(static_cast<long double>(p.raw()) / 256));
  }
  using Q1 = Fixed<int16_t, 1, unit::FractionOfMax>;
  CHECK(Q1::from_raw(3).round_to_int() == 2);
  CHECK(Q1::from_raw(-3).round_to_int() == -2);
}
