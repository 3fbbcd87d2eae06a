// Q31 primitives against their definitions, computed independently with 128-bit integers.
#include "common/runtime/q31.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

namespace q31 = fopid::runtime::q31;

namespace {

__extension__ typedef __int128 i128;  // exact reference arithmetic; GCC and Clang both provide it

// floor((x + 2^(s-1)) / 2^s) with exact 128-bit arithmetic and floor division written out.
std::int64_t ref_shr_round(std::int64_t x, int s) {
  if (s == 0) return x;
  const i128 num = static_cast<i128>(x) + (static_cast<i128>(1) << (s - 1));
  const i128 den = static_cast<i128>(1) << s;
  i128 q = num / den;  // truncates towards zero
  if ((num % den != 0) && (num < 0)) q -= 1;
  return static_cast<std::int64_t>(q);
}

}  // namespace

static_assert(q31::shr_round(3, 1) == 2, "1.5 rounds up");
static_assert(q31::shr_round(-3, 1) == -1, "-1.5 rounds up (ties towards +inf)");
static_assert(q31::shr_round(-5, 2) == -1, "-1.25 rounds to -1");
static_assert(q31::floor_shr(-1, 40) == -1, "floor of a small negative is -1");
static_assert(q31::sat32(std::int64_t{1} << 40) == INT32_MAX, "saturates high");
static_assert(q31::sat32(-(std::int64_t{1} << 40)) == INT32_MIN, "saturates low");

TEST(Q31, ShrRoundMatchesExactDefinition) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200000; ++i) {
    const auto x = static_cast<std::int64_t>(rng() >> (rng() % 64));
    const std::int64_t sx = (rng() & 1u) ? x : -x;
    const int s = static_cast<int>(rng() % 63);
    ASSERT_EQ(q31::shr_round(sx, s), ref_shr_round(sx, s)) << sx << " >> " << s;
  }
}

TEST(Q31, ShrRoundBoundedMatchesExactDefinitionInItsRange) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200000; ++i) {
    const int s = 1 + static_cast<int>(rng() % 61);
    // |x| + 2^(s-1) < 2^63: draw |x| below 2^62.
    const auto x = static_cast<std::int64_t>((rng() >> 2) >> (rng() % 62));
    const std::int64_t sx = (rng() & 1u) ? x : -x;
    ASSERT_EQ(q31::shr_round_bounded(sx, s), ref_shr_round(sx, s)) << sx << " >> " << s;
    if (s < 32) {
      ASSERT_EQ(q31::shr_round_short(sx, s), ref_shr_round(sx, s)) << sx << " >> " << s;
    }
  }
  EXPECT_EQ(q31::shr_round_bounded(-(std::int64_t{1} << 62), 31), -(std::int64_t{1} << 31));
  EXPECT_EQ(q31::shr_round_bounded((std::int64_t{1} << 62) - 1, 62), 1);
}

TEST(Q31, ShrRoundIsExactAtTheEndsOfTheRange) {
  // x + 2^(s-1) would overflow int64 here; the result must still be the exact rounded quotient.
  EXPECT_EQ(q31::shr_round(INT64_MAX, 1), std::int64_t{1} << 62);
  EXPECT_EQ(q31::shr_round(INT64_MAX - 1, 62), 2);
  EXPECT_EQ(q31::shr_round(INT64_MIN, 63), -1);
  EXPECT_EQ(q31::shr_round(INT64_MIN, 1), ref_shr_round(INT64_MIN, 1));
}

TEST(Q31, MulCoefRoundsAndSaturates) {
  // 0.5 * 0.5 = 0.25 exactly.
  EXPECT_EQ(q31::mul_coef(1 << 30, 1 << 30, 0), 1 << 29);
  // Gain 4 (m = 0.5, e = 3) on 0.5 saturates at the top of the range.
  EXPECT_EQ(q31::mul_coef(1 << 30, 1 << 30, 3), INT32_MAX);
  EXPECT_EQ(q31::mul_coef(-(1 << 30), 1 << 30, 3), INT32_MIN);
  // 3 * 2^-31 * 0.5: 1.5 LSB rounds to 2.
  EXPECT_EQ(q31::mul_coef(3, 1 << 30, 0), 2);
  EXPECT_EQ(q31::mul_coef(-3, 1 << 30, 0), -1);
}

TEST(Q31, ConversionRoundsToNearestAndSaturates) {
  EXPECT_EQ(q31::from_double(0.5, 1.0), 1 << 30);
  EXPECT_EQ(q31::from_double(2.0, 4.0), 1 << 30);
  EXPECT_EQ(q31::from_double(1.0, 1.0), INT32_MAX);
  EXPECT_EQ(q31::from_double(-1.0, 1.0), INT32_MIN);
  EXPECT_EQ(q31::from_double(-7.0, 1.0), INT32_MIN);
  EXPECT_DOUBLE_EQ(q31::to_double(1 << 29, 8.0), 2.0);
}
