#pragma once
// Coefficient tables written out by hand for tests, fuzzers and benchmarks, in any realisation:
//   DesignBuilder<rt::Float32>(-5.0f, 5.0f).p(0.5f).i(0.01f).d(0.2f, {{0.5f, -1.0f}}).design
// and the header fields of a table (format, realisation, sample time, full scales, design count).
#include <cstddef>
#include <initializer_list>

#include "common/runtime/table.hpp"

namespace fopid::runtime::test {

template <class R>
struct DesignBuilder {
  Design<R> design{};

  constexpr DesignBuilder(typename R::signal_type out_min, typename R::signal_type out_max) {
    design.out_min = out_min;
    design.out_max = out_max;
  }
  // Appends a branch: gain times the cascade of `sections`.
  constexpr DesignBuilder& branch(BranchKind kind, typename R::Gain gain,
                                  std::initializer_list<typename R::Section> sections = {}) {
    Branch<R>& b = design.branches[design.n_branches++];
    b.kind = kind;
    b.gain = gain;
    for (const auto& s : sections) b.sections[b.n_sections++] = s;
    return *this;
  }
  constexpr DesignBuilder& p(typename R::Gain gain, std::initializer_list<typename R::Section> sections = {}) {
    return branch(BranchKind::proportional, gain, sections);
  }
  constexpr DesignBuilder& i(typename R::Gain gain, std::initializer_list<typename R::Section> sections = {}) {
    return branch(BranchKind::integral, gain, sections);
  }
  constexpr DesignBuilder& d(typename R::Gain gain, std::initializer_list<typename R::Section> sections = {}) {
    return branch(BranchKind::derivative, gain, sections);
  }
};

// A table of N designs with its header filled in; the caller sets the designs and the checksum.
template <class R, std::size_t N>
constexpr Table<R, N> table_of(float ts_s, float error_full_scale, float command_full_scale) {
  Table<R, N> t{};
  t.format = kFormatVersion;
  t.realization = R::id;
  t.ts_s = ts_s;
  t.error_full_scale = error_full_scale;
  t.command_full_scale = command_full_scale;
  t.n_designs = static_cast<std::uint32_t>(N);
  return t;
}

}  // namespace fopid::runtime::test
