#pragma once
// Derivative on the measurement, u = C_PI(r - y) - D(y - y0), needs a design split in two: the
// law without its derivative branch (P and I, the design's limits) and the derivative branch
// alone, with limits that never bind (a saturated partial sum could not be undone afterwards).
// Every board and every simulation of one builds the pair here, so they cannot differ.
// Freestanding C++17, constexpr, header-only.
#include <cstdint>

#include "common/runtime/table.hpp"

namespace fopid::runtime {

namespace detail {
// Limits that never bind and a zero gain, per realisation.
template <class R>
struct Unbounded;
template <>
struct Unbounded<Float32> {
  static constexpr float lo = -1e30f, hi = 1e30f;
  static constexpr float zero_gain = 0.0f;
};
template <>
struct Unbounded<Float64> {
  static constexpr double lo = -1e300, hi = 1e300;
  static constexpr double zero_gain = 0.0;
};
template <>
struct Unbounded<Q31> {
  static constexpr std::int32_t lo = INT32_MIN, hi = INT32_MAX;
  static constexpr Q31::Gain zero_gain{0, 0};
};
}  // namespace detail

// The derivative branch alone. A design without one yields a zero-gain proportional branch.
template <class R>
constexpr Design<R> derivative_only(const Design<R>& d) {
  Design<R> out{};
  out.n_branches = 1;
  out.out_min = detail::Unbounded<R>::lo;
  out.out_max = detail::Unbounded<R>::hi;
  out.branches[0].kind = BranchKind::proportional;
  out.branches[0].gain = detail::Unbounded<R>::zero_gain;
  out.branches[0].n_sections = 0;
  for (std::uint32_t b = 0; b < d.n_branches; ++b) {
    if (d.branches[b].kind == BranchKind::derivative) out.branches[0] = d.branches[b];
  }
  return out;
}

// The design without its derivative branch, same limits.
template <class R>
constexpr Design<R> without_derivative(const Design<R>& d) {
  Design<R> out = d;
  out.n_branches = 0;
  for (std::uint32_t b = 0; b < d.n_branches; ++b) {
    if (d.branches[b].kind != BranchKind::derivative) out.branches[out.n_branches++] = d.branches[b];
  }
  for (std::uint32_t b = out.n_branches; b < kMaxBranches; ++b) out.branches[b] = {};
  return out;
}

}  // namespace fopid::runtime
