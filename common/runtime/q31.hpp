#pragma once
// Exactly specified Q31 fixed-point arithmetic for the controller runtime.
//
// Every operation here is defined on integers only, with no implementation-defined step, so a
// Q31 controller produces the same bits on a Cortex-M3 without FPU, a Cortex-M4F and an x86 host,
// with any conforming C++17 compiler:
//   * Q31 value q (int32) stands for q / 2^31 of a full scale; Q62 (int64) for q / 2^62.
//   * Products are exact (int32 x int32 -> int64, or int64 x int32 kept below 2^63 by the caller).
//   * shr_round(x, s) = floor((x + 2^(s-1)) / 2^s), i.e. round to nearest, ties towards +infinity,
//     exact for every int64 x (computed as floor(x / 2^s) plus the bit below, so x + 2^(s-1) is
//     never formed and cannot overflow). shr_round_bounded is the same function with one shift
//     fewer, for operands the caller has proven to lie below 2^62 in magnitude.
//   * floor(x / 2^s) is x >> s: arithmetic right shift of a negative number is defined since C++20
//     and is what every C++17 compiler we target does; the static_assert below makes a compiler
//     that did otherwise refuse the header rather than compute different bits.
//   * sat32(x) clamps an int64 into [INT32_MIN, INT32_MAX]; nothing ever wraps.
// Freestanding: no heap, no exceptions, no library calls.
#include <cstdint>

namespace fopid::runtime::q31 {

inline constexpr std::int32_t kMax = INT32_MAX;
inline constexpr std::int32_t kMin = INT32_MIN;
inline constexpr std::int64_t kOne = std::int64_t{1} << 31;  // 1.0 in Q31 (not representable in int32)

static_assert((std::int64_t{-3} >> 1) == -2 && (std::int32_t{-3} >> 1) == -2,
              "fopid runtime: Q31 arithmetic needs an arithmetic (flooring) right shift");

// floor(x / 2^s) for 0 <= s <= 63.
constexpr std::int64_t floor_shr(std::int64_t x, int s) { return s <= 0 ? x : x >> s; }

// Round-to-nearest (ties up) right shift by s in [0, 63]; s = 0 returns x unchanged.
// floor((x + 2^(s-1)) / 2^s) = floor(x / 2^s) + [the remainder of x / 2^s is >= 2^(s-1)], and that
// bracket is the lowest bit of floor(x / 2^(s-1)).
constexpr std::int64_t shr_round(std::int64_t x, int s) {
  if (s <= 0) return x;
  return (x >> s) + ((x >> (s - 1)) & 1);
}

// The same value as shr_round(x, s) for s in [1, 62] when |x| + 2^(s-1) < 2^63 (the caller
// proves it): then x + 2^(s-1) cannot overflow and one shift suffices.
constexpr std::int64_t shr_round_bounded(std::int64_t x, int s) {
  return (x + (std::int64_t{1} << (s - 1))) >> s;
}

// The same value again for s in [1, 31] under the same bound, written on 32-bit halves: a 64-bit
// shift by a run-time count is a branchy sequence or a library call on a 32-bit core, a shift
// known to be below 32 is four instructions.
constexpr std::int64_t shr_round_short(std::int64_t x, int s) {
  const std::int64_t t = x + static_cast<std::int64_t>(std::uint32_t{1} << (s - 1));
  const auto lo = static_cast<std::uint32_t>(t);
  const auto hi = static_cast<std::int32_t>(t >> 32);
  const std::uint32_t rlo = (lo >> s) | (static_cast<std::uint32_t>(hi) << (32 - s));
  const std::int32_t rhi = hi >> s;
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(static_cast<std::uint32_t>(rhi)) << 32) | rlo);
}

constexpr std::int32_t sat32(std::int64_t x) {
  if (x > kMax) return kMax;
  if (x < kMin) return kMin;
  return static_cast<std::int32_t>(x);
}

constexpr std::int64_t clamp64(std::int64_t x, std::int64_t lo, std::int64_t hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

// Multiply Q31 a by a coefficient m * 2^(e - 31), m an int32 mantissa, e in [-31, 31]:
// result in Q31, rounded and saturated. Used for gains and section feed-through coefficients.
constexpr std::int32_t mul_coef(std::int32_t a, std::int32_t m, int e) {
  const std::int64_t p = static_cast<std::int64_t>(a) * static_cast<std::int64_t>(m);
  return sat32(shr_round(p, 31 - e));
}

// Conversion helpers for callers that hold engineering values (host tests, boards with an FPU).
// x / full_scale is rounded to nearest (ties away from zero) and saturated; NaN maps to 0.
// An M3 without FPU does not need these: it scales its ADC integers so that 2^31 is full scale.
constexpr std::int32_t from_double(double x, double full_scale) {
  const double r = x / full_scale * 2147483648.0;
  if (!(r == r)) return 0;
  if (r >= 2147483647.0) return kMax;
  if (r <= -2147483648.0) return kMin;
  const double t = r >= 0.0 ? r + 0.5 : r - 0.5;
  return static_cast<std::int32_t>(t);
}

constexpr double to_double(std::int32_t q, double full_scale) {
  return static_cast<double>(q) / 2147483648.0 * full_scale;
}

}  // namespace fopid::runtime::q31
