#pragma once
// Coefficient tables of the controller runtime: the format `fopid-tune emit` writes and
// fopid::runtime::Controller consumes. Freestanding C++17: no heap, no exceptions, no RTTI.
//
// A design is P + integral branch + derivative branch; each branch is `gain` times a cascade of
// first-order sections; the integral branch ends with a trapezoidal integrator (1 + z^-1)/(1 - z^-1)
// into which the branch gain (already multiplied by Ts/2 by the emitter) is folded.
//
// Section, delta form (why: Oustaloup poles sit at z = 0.99998 at 1 ms and 0.999998 at 0.1 ms; a
// float32 biquad or "p" coefficient rounds them onto z = 1, but 1 - p keeps 24 significant bits):
//     y[n]   = x[n] + c * v[n]
//     v[n+1] = v[n] + dp * (x[n] - v[n])
//   which is exactly H(z) = (1 - q z^-1) / (1 - p z^-1) with p = 1 - dp and q = 1 - dp * (1 + c).
//   v is a unity-DC-gain low-pass of x, so states never exceed the input range (good for Q31), the
//   section's DC gain is 1 + c = (1 - q) / (1 - p) and its gain at z = -1 is about 1.
//   A differentiator with roll-off is the same section with q = 1, i.e. c = -1.
//
// Stored coefficients per realisation:
//   Float32 / Float64: dp, c, gain as floating-point numbers.
//   Q31:   dp = dp_q * 2^-(31 + dp_sh), dp_q in [1, 2^31 - 1], dp_sh in [0, 40]
//          c  = c_q * 2^(c_exp - 31),   c_exp in [-31, 15]
//          gain = g_q * 2^(g_exp - 31), g_exp in [-31, 31]; for the integral branch (gain applied to
//          each integrator increment, i.e. gain * (x[n] + x[n-1]) is added) g_exp in [-62, -1], so
//          |gain| < 1/2 (Ki * Ts / 2 with the cascade's high-frequency gain, far below that).
//
// Signal scaling (Q31): the error input e_q31 = e / error_full_scale * 2^31 and the command output
// u = u_q31 * command_full_scale / 2^31 (both full scales stored in the table, engineering units,
// e.g. pu). An M3 without FPU scales its integer measurements so that 2^31 is error_full_scale and
// never touches a float. The emitter has already folded error_full_scale / command_full_scale into
// the gains. Float realisations work directly in engineering units (full scales are informational).
//
// validate(table) is constexpr: an emitted header static_asserts it, so a corrupted or hand-edited
// table (including one whose checksum no longer matches its content) does not compile.
#include <cstddef>
#include <cstdint>

namespace fopid::runtime {

inline constexpr std::uint32_t kFormatVersion = 1;
inline constexpr std::size_t kMaxSections = 24;  // per branch: 2N+1 Oustaloup sections (N <= 11) + roll-off
inline constexpr std::size_t kMaxBranches = 3;

enum class BranchKind : std::uint8_t { proportional = 0, integral = 1, derivative = 2 };

// ---- realisations -------------------------------------------------------------------------------

template <typename T, std::uint32_t Id>
struct FloatRealization {
  using signal_type = T;
  struct Section {
    T dp;
    T c;
  };
  using Gain = T;
  static constexpr std::uint32_t id = Id;
};
using Float32 = FloatRealization<float, 1>;
using Float64 = FloatRealization<double, 3>;

struct Q31 {
  using signal_type = std::int32_t;
  struct Section {
    std::int32_t dp_q;
    std::int8_t dp_sh;
    std::int32_t c_q;
    std::int8_t c_exp;
  };
  struct Gain {
    std::int32_t q;
    std::int8_t exp;
  };
  static constexpr std::uint32_t id = 2;
};

// ---- tables -------------------------------------------------------------------------------------

template <class R>
struct Branch {
  BranchKind kind;
  typename R::Gain gain;
  std::uint32_t n_sections;
  typename R::Section sections[kMaxSections];
};

template <class R>
struct Design {
  std::uint32_t n_branches;
  Branch<R> branches[kMaxBranches];
  typename R::signal_type out_min;  // command saturation, signal units (pu, or Q31 of command FS)
  typename R::signal_type out_max;
};

template <class R, std::size_t NDesigns>
struct Table {
  std::uint32_t format;              // kFormatVersion
  std::uint32_t realization;         // R::id, so a table cannot be fed to the wrong controller
  float ts_s;                        // sample time the coefficients were computed for
  float error_full_scale;            // engineering value of 2^31 at the error input (Q31)
  float command_full_scale;          // engineering value of 2^31 at the command output (Q31)
  std::uint32_t n_designs;           // == NDesigns
  Design<R> designs[NDesigns];
  std::uint32_t checksum;            // content_checksum() of everything above
};

// ---- checksum: FNV-1a (32 bit) over a canonical stream of 32-bit words ---------------------------
// Words are fed least significant byte first; floats by their IEEE-754 bit pattern; signed fields
// as their two's-complement 32-bit pattern. The host emitter computes the same function.

struct Fnv1a {
  std::uint32_t h = 2166136261u;
  constexpr void word(std::uint32_t w) {
    for (int i = 0; i < 4; ++i) {
      h ^= (w >> (8 * i)) & 0xFFu;
      h *= 16777619u;
    }
  }
  constexpr void f32(float x) { word(__builtin_bit_cast(std::uint32_t, x)); }
  constexpr void f64(double x) {
    const auto b = __builtin_bit_cast(std::uint64_t, x);
    word(static_cast<std::uint32_t>(b & 0xFFFFFFFFu));
    word(static_cast<std::uint32_t>(b >> 32));
  }
  constexpr void i32(std::int32_t x) { word(static_cast<std::uint32_t>(x)); }
};

namespace detail {
constexpr void hash_value(Fnv1a& f, float x) { f.f32(x); }
constexpr void hash_value(Fnv1a& f, double x) { f.f64(x); }
constexpr void hash_value(Fnv1a& f, std::int32_t x) { f.i32(x); }

template <class R>
struct Hasher;
template <typename T, std::uint32_t Id>
struct Hasher<FloatRealization<T, Id>> {
  using R = FloatRealization<T, Id>;
  static constexpr void section(Fnv1a& f, const typename R::Section& s) {
    hash_value(f, s.dp);
    hash_value(f, s.c);
  }
  static constexpr void gain(Fnv1a& f, const typename R::Gain& g) { hash_value(f, g); }
};
template <>
struct Hasher<Q31> {
  static constexpr void section(Fnv1a& f, const Q31::Section& s) {
    f.i32(s.dp_q);
    f.i32(s.dp_sh);
    f.i32(s.c_q);
    f.i32(s.c_exp);
  }
  static constexpr void gain(Fnv1a& f, const Q31::Gain& g) {
    f.i32(g.q);
    f.i32(g.exp);
  }
};
}  // namespace detail

// Checksum of a table given as its header fields and a designs array (the form the host emitter
// holds before it knows the table's size at compile time).
template <class R>
constexpr std::uint32_t content_checksum(std::uint32_t format, std::uint32_t realization, float ts_s,
                                         float error_full_scale, float command_full_scale,
                                         std::uint32_t n_designs, const Design<R>* designs,
                                         std::size_t count) {
  Fnv1a f;
  f.word(format);
  f.word(realization);
  f.f32(ts_s);
  f.f32(error_full_scale);
  f.f32(command_full_scale);
  f.word(n_designs);
  for (std::size_t d = 0; d < count; ++d) {
    const Design<R>& des = designs[d];
    f.word(des.n_branches);
    detail::hash_value(f, des.out_min);
    detail::hash_value(f, des.out_max);
    for (std::size_t b = 0; b < des.n_branches && b < kMaxBranches; ++b) {
      const Branch<R>& br = des.branches[b];
      f.word(static_cast<std::uint32_t>(br.kind));
      detail::Hasher<R>::gain(f, br.gain);
      f.word(br.n_sections);
      for (std::size_t s = 0; s < br.n_sections && s < kMaxSections; ++s) {
        detail::Hasher<R>::section(f, br.sections[s]);
      }
    }
  }
  return f.h;
}

template <class R, std::size_t N>
constexpr std::uint32_t content_checksum(const Table<R, N>& t) {
  return content_checksum<R>(t.format, t.realization, t.ts_s, t.error_full_scale,
                             t.command_full_scale, t.n_designs, t.designs, N);
}

// ---- validation ---------------------------------------------------------------------------------

enum class TableStatus : std::uint8_t {
  ok = 0,
  bad_format,
  wrong_realization,
  bad_ts,
  bad_full_scale,
  bad_design_count,
  bad_branch_count,
  bad_branch_kind,
  two_integrators,
  too_many_sections,
  bad_section,   // pole outside (0, 1) in z, non-finite or out-of-range coefficient
  bad_gain,
  bad_limits,
  bad_checksum,
};

constexpr const char* to_string(TableStatus s) {
  switch (s) {
    case TableStatus::ok: return "ok";
    case TableStatus::bad_format: return "unknown table format version";
    case TableStatus::wrong_realization: return "table realisation does not match the controller";
    case TableStatus::bad_ts: return "ts_s is not a positive finite number";
    case TableStatus::bad_full_scale: return "full scale is not a positive finite number";
    case TableStatus::bad_design_count: return "n_designs does not match the table size";
    case TableStatus::bad_branch_count: return "a design has 0 or more than 3 branches";
    case TableStatus::bad_branch_kind: return "unknown branch kind";
    case TableStatus::two_integrators: return "a design has more than one integral branch";
    case TableStatus::too_many_sections: return "a branch has more sections than kMaxSections";
    case TableStatus::bad_section: return "a section coefficient is out of range (pole must be in (0,1))";
    case TableStatus::bad_gain: return "a gain is non-finite or out of range";
    case TableStatus::bad_limits: return "saturation limits are not finite with out_min < out_max";
    case TableStatus::bad_checksum: return "checksum does not match the table content";
  }
  return "unknown status";
}

namespace detail {
template <typename T>
constexpr bool finite(T x) {
  return x == x && x - x == T{0};
}

template <class R>
struct Checker;
template <typename T, std::uint32_t Id>
struct Checker<FloatRealization<T, Id>> {
  using R = FloatRealization<T, Id>;
  // dp in (0, 1]: pole p = 1 - dp in [0, 1), i.e. stable and not oscillating.
  static constexpr bool section(const typename R::Section& s) {
    return finite(s.dp) && finite(s.c) && s.dp > T{0} && s.dp <= T{1};
  }
  static constexpr bool gain(const typename R::Gain& g, BranchKind) { return finite(g); }
  static constexpr bool limits(T lo, T hi) { return finite(lo) && finite(hi) && lo < hi; }
};
template <>
struct Checker<Q31> {
  static constexpr bool section(const Q31::Section& s) {
    if (s.dp_q <= 0 || s.dp_sh < 0 || s.dp_sh > 40) return false;
    // c_exp <= 15 (|c| < 2^15): the runtime forms c v in Q47 (controller.hpp).
    return s.c_exp >= -31 && s.c_exp <= 15;
  }
  static constexpr bool gain(const Q31::Gain& g, BranchKind k) {
    if (k == BranchKind::integral) return g.exp >= -62 && g.exp <= -1;
    return g.exp >= -31 && g.exp <= 31;
  }
  static constexpr bool limits(std::int32_t lo, std::int32_t hi) { return lo < hi; }
};
}  // namespace detail

template <class R, std::size_t N>
constexpr TableStatus validate(const Table<R, N>& t) {
  if (t.format != kFormatVersion) return TableStatus::bad_format;
  if (t.realization != R::id) return TableStatus::wrong_realization;
  if (!detail::finite(t.ts_s) || !(t.ts_s > 0.0f)) return TableStatus::bad_ts;
  if (!detail::finite(t.error_full_scale) || !(t.error_full_scale > 0.0f) ||
      !detail::finite(t.command_full_scale) || !(t.command_full_scale > 0.0f)) {
    return TableStatus::bad_full_scale;
  }
  if (t.n_designs != N || N == 0) return TableStatus::bad_design_count;
  for (std::size_t d = 0; d < N; ++d) {
    const Design<R>& des = t.designs[d];
    if (des.n_branches == 0 || des.n_branches > kMaxBranches) return TableStatus::bad_branch_count;
    int integrators = 0;
    for (std::size_t b = 0; b < des.n_branches; ++b) {
      const Branch<R>& br = des.branches[b];
      if (br.kind != BranchKind::proportional && br.kind != BranchKind::integral &&
          br.kind != BranchKind::derivative) {
        return TableStatus::bad_branch_kind;
      }
      if (br.kind == BranchKind::integral && ++integrators > 1) return TableStatus::two_integrators;
      if (br.n_sections > kMaxSections) return TableStatus::too_many_sections;
      for (std::size_t s = 0; s < br.n_sections; ++s) {
        if (!detail::Checker<R>::section(br.sections[s])) return TableStatus::bad_section;
      }
      if (!detail::Checker<R>::gain(br.gain, br.kind)) return TableStatus::bad_gain;
    }
    if (!detail::Checker<R>::limits(des.out_min, des.out_max)) return TableStatus::bad_limits;
  }
  if (t.checksum != content_checksum(t)) return TableStatus::bad_checksum;
  return TableStatus::ok;
}

}  // namespace fopid::runtime
