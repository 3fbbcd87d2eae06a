#include "host/design/fractional.hpp"
#include "host/design/enum_names.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "host/design/input_error.hpp"

namespace fopid::design {

namespace {

using cd = std::complex<double>;

// (z + j w) / (p + j w) without a complex division: this is the inner loop of every Oustaloup
// evaluation, and std::complex division goes through the slow NaN-safe library routine.
inline cd section_ratio(double z, double p, double w) {
  const double inv = 1.0 / (p * p + w * w);
  return {(z * p + w * w) * inv, w * (p - z) * inv};
}

// a * b without the NaN-recovery branch of std::complex multiplication (inputs are finite)
inline cd mul(cd a, cd b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

inline cd times_j_power(cd x, int n) {
  // multiply by j^n
  switch (((n % 4) + 4) % 4) {
    case 0: return x;
    case 1: return {-x.imag(), x.real()};
    case 2: return -x;
    default: return {x.imag(), -x.real()};
  }
}

bool finite(double x) { return std::isfinite(x); }

}  // namespace

cd RealZpk::at(cd s) const {
  cd h{gain, 0.0};
  for (double z : zeros_rad_s) h *= (s + z);
  for (double p : poles_rad_s) h /= (s + p);
  return h;
}

cd RealZpk::response(double w_rad_s) const {
  cd h{gain, 0.0};
  const std::size_t pairs = std::min(zeros_rad_s.size(), poles_rad_s.size());
  for (std::size_t i = 0; i < pairs; ++i) {
    h = mul(h, section_ratio(zeros_rad_s[i], poles_rad_s[i], w_rad_s));
  }
  for (std::size_t i = pairs; i < zeros_rad_s.size(); ++i) h *= cd{zeros_rad_s[i], w_rad_s};
  for (std::size_t i = pairs; i < poles_rad_s.size(); ++i) h /= cd{poles_rad_s[i], w_rad_s};
  return h;
}

RealZpk oustaloup(double alpha, int order, double wb_rad_s, double wh_rad_s) {
  validate_band(order, wb_rad_s, wh_rad_s);
  if (!finite(alpha)) throw InputError("Oustaloup exponent alpha must be finite");
  RealZpk h;
  const double ratio = wh_rad_s / wb_rad_s;
  const double pairs = 2.0 * order + 1.0;
  h.zeros_rad_s.reserve(static_cast<std::size_t>(2 * order + 1));
  h.poles_rad_s.reserve(static_cast<std::size_t>(2 * order + 1));
  for (int k = -order; k <= order; ++k) {
    const double base = k + order;
    h.zeros_rad_s.push_back(wb_rad_s * std::pow(ratio, (base + 0.5 * (1.0 - alpha)) / pairs));
    h.poles_rad_s.push_back(wb_rad_s * std::pow(ratio, (base + 0.5 * (1.0 + alpha)) / pairs));
  }
  h.gain = std::pow(wh_rad_s, alpha);
  return h;
}

RealZpk refined_oustaloup(double alpha, int order, double wb_rad_s, double wh_rad_s, double b,
                          double d) {
  validate_band(order, wb_rad_s, wh_rad_s);
  if (!finite(alpha) || !(alpha > 0.0) || !(alpha < 1.0)) {
    throw InputError(fmt::format(
        "refined Oustaloup needs 0 < alpha < 1 (got alpha = {}); split the integer part", alpha));
  }
  RealZpk h = oustaloup(alpha, order, wb_rad_s, wh_rad_s);
  // (d s^2 + b wh s) / (d (1 - a) s^2 + b wh s + d a)
  //   = s (s + b wh / d) / ((1 - a) (s + p1) (s + p2)),  p1 + p2 = b wh / (d (1 - a)),
  //   p1 p2 = a / (1 - a); both roots are real and negative for 0 < a < 1 and b wh > 2 d.
  const double sum = b * wh_rad_s / (d * (1.0 - alpha));
  const double prod = alpha / (1.0 - alpha);
  const double disc = sum * sum - 4.0 * prod;
  if (!(disc >= 0.0)) {
    throw InputError(fmt::format(
        "refined Oustaloup: wh = {} rad/s too low for real poles of the correction term", wh_rad_s));
  }
  const double big = 0.5 * (sum + std::sqrt(disc));
  const double small = prod / big;  // the stable form of the smaller root
  h.zeros_rad_s.push_back(b * wh_rad_s / d);
  h.zeros_rad_s.push_back(0.0);
  h.poles_rad_s.push_back(big);
  h.poles_rad_s.push_back(small);
  h.gain = std::pow(d * wh_rad_s / b, alpha) / (1.0 - alpha);
  return h;
}

void validate_band(int order, double wb_rad_s, double wh_rad_s) {
  if (order < kMinOrder || order > kMaxOrder) {
    throw InputError("order", fmt::format("`order` {} is outside [{}, {}] (N: 2N+1 zero/pole pairs)", order,
                                          kMinOrder, kMaxOrder));
  }
  if (!finite(wb_rad_s) || !(wb_rad_s > 0.0)) {
    throw InputError("band", fmt::format("`band` [WB, WH]: the lower edge WB = {} rad/s must be finite and > 0", wb_rad_s));
  }
  if (!finite(wh_rad_s) || !(wh_rad_s > wb_rad_s)) {
    throw InputError(
        "band", fmt::format("`band` [WB, WH] must satisfy WB < WH (got WB = {}, WH = {} rad/s)", wb_rad_s, wh_rad_s));
  }
}


void validate(const ApproxOptions& o) {
  if (o.method == Approx::exact) return;
  validate_band(o.order, o.wb_rad_s, o.wh_rad_s);
  if (o.method == Approx::refined && !o.split_integer) {
    throw InputError("split_integer", "`!split_integer` is only defined for `approx` oustaloup: the refined filter "
                     "needs an exponent in (0, 1)");
  }
}

namespace {
constexpr EnumNames<Approx, 3> kApproxNames{{{{Approx::exact, "exact"}, {Approx::oustaloup, "oustaloup"},
                                              {Approx::refined, "refined"}}}};
}  // namespace

const char* to_string(Approx method) { return kApproxNames.name(method); }

Approx approx_from_string(const std::string& name) { return kApproxNames.parse(name, "approx"); }

std::string describe(const ApproxOptions& o) {
  const char* split = o.split_integer ? "integer part split off (s^a = s^n s^f, 0 <= f < 1)"
                                      : "exponent approximated directly (no integer split)";
  switch (o.method) {
    case Approx::exact: return "exact fractional operators (j w)^a, principal branch";
    case Approx::oustaloup:
      return fmt::format(
          "Oustaloup, FOMCON oustafod convention: N = {} -> {} real zero/pole pairs on [{:g}, {:g}] "
          "rad/s, gain wh^a; {}",
          o.order, 2 * o.order + 1, o.wb_rad_s, o.wh_rad_s, split);
    case Approx::refined:
      return fmt::format(
          "refined Oustaloup (Xue/Chen new_fod, b = 10, d = 9): N = {} -> {} pairs plus a "
          "second-order correction on [{:g}, {:g}] rad/s; {}",
          o.order, 2 * o.order + 1, o.wb_rad_s, o.wh_rad_s, split);
  }
  return "?";
}

cd exact_power_response(double alpha, double w_rad_s) {
  const double mag = std::pow(w_rad_s, alpha);
  const double ph = alpha * std::numbers::pi / 2.0;
  return {mag * std::cos(ph), mag * std::sin(ph)};
}

FractionalPower realise_power(double alpha, const ApproxOptions& o) {
  validate(o);
  if (!finite(alpha)) throw InputError("fractional exponent must be finite");
  FractionalPower fp;
  fp.alpha = alpha;
  if (o.method == Approx::exact) {
    fp.exact = true;
    fp.exact_unit = std::polar(1.0, alpha * std::numbers::pi / 2.0);
    return fp;
  }
  fp.exact = false;
  double frac = alpha;
  if (o.split_integer) {
    const double n = std::floor(alpha);
    fp.integer_power = static_cast<int>(n);
    frac = alpha - n;
  }
  if (frac == 0.0) return fp;
  RealZpk h = o.method == Approx::oustaloup ? oustaloup(frac, o.order, o.wb_rad_s, o.wh_rad_s)
                                            : refined_oustaloup(frac, o.order, o.wb_rad_s, o.wh_rad_s);
  // A zero exactly at the origin is a pure s: keep it symbolic so realisations see the integer
  // power (and a later cancellation against an integrator is explicit, not a near-cancellation).
  RealZpk cleaned;
  cleaned.gain = h.gain;
  cleaned.poles_rad_s = h.poles_rad_s;
  for (double z : h.zeros_rad_s) {
    if (z == 0.0) {
      ++fp.integer_power;
    } else {
      cleaned.zeros_rad_s.push_back(z);
    }
  }
  fp.factors.push_back(std::move(cleaned));
  return fp;
}

cd FractionalPower::at(cd s) const {
  if (exact) return std::exp(alpha * std::log(s));
  cd h = std::pow(s, integer_power);
  for (const auto& f : factors) h *= f.at(s);
  return h;
}

cd FractionalPower::response(double w_rad_s) const {
  if (exact) return std::pow(w_rad_s, alpha) * exact_unit;
  cd h{std::pow(w_rad_s, integer_power), 0.0};
  h = times_j_power(h, integer_power);
  for (const auto& f : factors) h = mul(h, f.response(w_rad_s));
  return h;
}

}  // namespace fopid::design
