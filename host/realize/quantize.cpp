#include "host/realize/quantize.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "host/design/enum_names.hpp"
#include "host/design/input_error.hpp"

namespace fopid::realize {

namespace {
constexpr design::EnumNames<Realization, 3> kRealizationNames{
    {{{Realization::float32, "float32"}, {Realization::q31, "q31"}, {Realization::float64, "float64"}}}};
}  // namespace

const char* to_string(Realization r) { return kRealizationNames.name(r); }

Realization parse_realization(const std::string& s) { return kRealizationNames.parse(s, "realization"); }

Mantissa to_mantissa(double x, int e_min, int e_max) {
  if (!std::isfinite(x)) throw design::InputError("coefficient is not finite");
  if (x == 0.0) return {0, e_min};
  int e = std::ilogb(x);  // 2^e <= |x| < 2^(e+1): m fits at e only for x = -2^e, else at e + 1
  if (e < e_min) e = e_min;
  for (; e <= e_max; ++e) {
    const double m = std::nearbyint(std::ldexp(x, 31 - e));
    if (m <= 2147483647.0 && m >= -2147483648.0) return {static_cast<std::int32_t>(m), e};
  }
  throw design::InputError("coefficient " + std::to_string(x) + " exceeds the Q31 range 2^" +
                              std::to_string(e_max));
}

namespace {

// Narrowing to float32, range-checked: beyond FLT_MAX a cast gives infinity, which no header can
// hold and no loop survives. Below FLT_MIN the value becomes denormal or zero, which is what the
// target computes with, so that is kept.
double to_float32(double x, const std::string& what) {
  if (!std::isfinite(x) || std::fabs(x) > static_cast<double>(std::numeric_limits<float>::max())) {
    throw design::InputError("gains", fmt::format("{} = {:g} does not fit float32 (largest magnitude {:g}): the "
                                                  "`gains` are too large for `realization` float32",
                                                  what, x, static_cast<double>(std::numeric_limits<float>::max())));
  }
  return static_cast<double>(static_cast<float>(x));
}

StoredSection store(const DeltaSection& s, Realization r) {
  StoredSection o;
  o.integrator = s.integrator;
  if (s.integrator) return o;
  if (r == Realization::float32) {
    o.dp = to_float32(s.dp, "a section pole offset");
    o.c = to_float32(s.c, "a section coefficient");
  } else if (r == Realization::float64) {
    o.dp = s.dp;
    o.c = s.c;
  } else {
    // dp in (0, 1]: dp_q normalised to [2^30, 2^31), dp = dp_q 2^-(31 + dp_sh).
    if (!(s.dp > 0.0) || s.dp > 1.0) throw design::InputError("section pole outside (0, 1) in z");
    int sh = -std::ilogb(s.dp) - 1;
    if (sh < 0) sh = 0;
    double m = std::nearbyint(std::ldexp(s.dp, 31 + sh));
    if (m > 2147483647.0) {  // rounded up to 2^31: one more bit of exponent
      --sh;
      m = std::nearbyint(std::ldexp(s.dp, 31 + sh));
    }
    if (sh > 40) throw design::InputError("section pole too close to z = 1 for Q31 (dp < 2^-40)");
    o.dp_q = static_cast<std::int32_t>(m);
    o.dp_sh = sh;
    const Mantissa c = to_mantissa(s.c, -31, 31);
    o.c_q = c.m;
    o.c_exp = c.e;
    o.dp = std::ldexp(static_cast<double>(o.dp_q), -(31 + o.dp_sh));
    o.c = std::ldexp(static_cast<double>(o.c_q), o.c_exp - 31);
  }
  return o;
}

}  // namespace

QuantizedDesign quantize(const DiscreteController& d, Realization r, const Scaling& sc, const Limits& lim) {
  if (!(sc.error_full_scale > 0.0) || !(sc.command_full_scale > 0.0) ||
      !std::isfinite(sc.error_full_scale) || !std::isfinite(sc.command_full_scale)) {
    throw design::InputError("full scales must be positive and finite");
  }
  if (!std::isfinite(lim.out_min) || !std::isfinite(lim.out_max) || !(lim.out_min < lim.out_max)) {
    throw design::InputError("saturation limits must be finite with out_min < out_max");
  }
  const double float_max = static_cast<double>(std::numeric_limits<float>::max());
  if (r == Realization::float32 && (std::fabs(lim.out_min) > float_max || std::fabs(lim.out_max) > float_max)) {
    throw design::InputError("limits", fmt::format("`limits` [{:g}, {:g}] do not fit float32 (largest magnitude {:g})",
                                                   lim.out_min, lim.out_max, float_max));
  }
  QuantizedDesign q;
  q.realization = r;
  q.ts_s = d.ts_s;
  q.scaling = sc;
  q.limits = lim;
  if (r == Realization::q31) {
    const double fs = sc.command_full_scale;
    if (lim.out_min < -fs || lim.out_max > fs) {
      throw design::InputError("saturation limits must lie within +-command_full_scale for Q31");
    }
    const auto to_q = [&](double v) {
      const double m = std::nearbyint(v / fs * 2147483648.0);
      return static_cast<std::int32_t>(std::fmin(2147483647.0, std::fmax(-2147483648.0, m)));
    };
    q.out_min_q = to_q(lim.out_min);
    q.out_max_q = to_q(lim.out_max);
  }
  for (const auto& b : d.branches) {
    QuantizedBranch qb;
    qb.name = b.name;
    qb.kind = b.kind;
    for (const auto& s : b.sections) qb.stored.push_back(store(s, r));
    if (r == Realization::float32) {
      qb.stored_gain.value = to_float32(b.gain, "branch " + b.name + " gain");
    } else if (r == Realization::float64) {
      qb.stored_gain.value = b.gain;
    } else {
      const double g = b.gain * sc.error_full_scale / sc.command_full_scale;
      const bool integral = b.kind == runtime::BranchKind::integral;
      Mantissa m{};
      try {
        m = to_mantissa(g, integral ? -62 : -31, integral ? -1 : 31);
      } catch (const design::InputError&) {
        throw design::InputError("branch " + b.name + ": gain " + std::to_string(g) +
                                    " (Q31 domain) is out of range" +
                                    (integral ? " (integrator increment gain must be below 1/2)" : ""));
      }
      qb.stored_gain.q = m.m;
      qb.stored_gain.exp = m.e;
      qb.stored_gain.value = std::ldexp(static_cast<double>(m.m), m.e - 31) * sc.command_full_scale /
                             sc.error_full_scale;
    }
    q.branches.push_back(std::move(qb));
  }
  return q;
}

DiscreteController effective(const QuantizedDesign& q) {
  DiscreteController d;
  d.ts_s = q.ts_s;
  for (const auto& b : q.branches) {
    DiscreteBranch db;
    db.name = b.name;
    db.kind = b.kind;
    db.gain = b.stored_gain.value;
    for (const auto& s : b.stored) db.sections.push_back(DeltaSection{s.dp, s.c, s.integrator});
    d.branches.push_back(std::move(db));
  }
  return d;
}

namespace {
template <class R, class Fill>
runtime::Design<R> to_runtime(const QuantizedDesign& q, Fill fill) {
  runtime::Design<R> d{};
  if (q.branches.size() > runtime::kMaxBranches) throw design::InputError("more than 3 branches");
  d.n_branches = static_cast<std::uint32_t>(q.branches.size());
  for (std::size_t b = 0; b < q.branches.size(); ++b) {
    const QuantizedBranch& qb = q.branches[b];
    runtime::Branch<R>& rb = d.branches[b];
    rb.kind = qb.kind;
    std::uint32_t n = 0;
    for (const auto& s : qb.stored) {
      if (s.integrator) continue;  // implicit at the end of an integral branch
      if (n >= runtime::kMaxSections) throw design::InputError("branch " + qb.name + ": too many sections");
      fill(rb.sections[n], s);
      ++n;
    }
    rb.n_sections = n;
    fill(rb.gain, qb.stored_gain);
  }
  fill(d, q);
  return d;
}
}  // namespace

runtime::Design<runtime::Float32> to_runtime_f32(const QuantizedDesign& q) {
  struct F {
    void operator()(runtime::Float32::Section& o, const StoredSection& s) const {
      o = {static_cast<float>(s.dp), static_cast<float>(s.c)};
    }
    void operator()(float& o, const StoredGain& g) const { o = static_cast<float>(g.value); }
    void operator()(runtime::Design<runtime::Float32>& d, const QuantizedDesign& qd) const {
      d.out_min = static_cast<float>(qd.limits.out_min);
      d.out_max = static_cast<float>(qd.limits.out_max);
    }
  };
  return to_runtime<runtime::Float32>(q, F{});
}

runtime::Design<runtime::Float64> to_runtime_f64(const QuantizedDesign& q) {
  struct F {
    void operator()(runtime::Float64::Section& o, const StoredSection& s) const { o = {s.dp, s.c}; }
    void operator()(double& o, const StoredGain& g) const { o = g.value; }
    void operator()(runtime::Design<runtime::Float64>& d, const QuantizedDesign& qd) const {
      d.out_min = qd.limits.out_min;
      d.out_max = qd.limits.out_max;
    }
  };
  return to_runtime<runtime::Float64>(q, F{});
}

runtime::Design<runtime::Q31> to_runtime_q31(const QuantizedDesign& q) {
  struct F {
    void operator()(runtime::Q31::Section& o, const StoredSection& s) const {
      o = {s.dp_q, static_cast<std::int8_t>(s.dp_sh), s.c_q, static_cast<std::int8_t>(s.c_exp)};
    }
    void operator()(runtime::Q31::Gain& o, const StoredGain& g) const {
      o = {g.q, static_cast<std::int8_t>(g.exp)};
    }
    void operator()(runtime::Design<runtime::Q31>& d, const QuantizedDesign& qd) const {
      d.out_min = qd.out_min_q;
      d.out_max = qd.out_max_q;
    }
  };
  return to_runtime<runtime::Q31>(q, F{});
}

}  // namespace fopid::realize
