#include "host/design/argument_principle.hpp"

#include <cmath>
#include <numbers>

namespace fopid::design {

namespace {

constexpr double kMaxStepRad = 0.3;
constexpr int kMaxDepth = 40;

// Evaluations of f one winding count may take: far above the few thousand a resolvable loop
// needs, far below the 2^40 that a phase that never settles (a NaN on the path) would ask for.
constexpr long kMaxEvaluations = 1000000;

struct Walker {
  const std::function<std::complex<double>(double)>& f;  // f(t) along the path parameter
  bool resolved = true;
  bool finite = true;
  long evaluations = 0;

  // phase change from t0 to t1, bisecting until each step turns by less than kMaxStepRad
  double change(double t0, std::complex<double> f0, double t1, std::complex<double> f1,
                int depth) {
    const std::complex<double> turn = f1 * std::conj(f0);
    const double d = std::atan2(turn.imag(), turn.real());
    if (!std::isfinite(d)) {
      // No bisection can unwrap a phase that is not a number.
      finite = false;
      resolved = false;
      return 0.0;
    }
    if (std::fabs(d) <= kMaxStepRad) return d;
    if (depth >= kMaxDepth || evaluations >= kMaxEvaluations || !resolved) {
      resolved = false;
      return d;
    }
    ++evaluations;
    const double tm = 0.5 * (t0 + t1);
    const std::complex<double> fm = f(tm);
    return change(t0, f0, tm, fm, depth + 1) + change(tm, fm, t1, f1, depth + 1);
  }

  double along(double t0, double t1, int steps) {
    double total = 0.0;
    double ta = t0;
    std::complex<double> fa = f(ta);
    for (int i = 1; i <= steps; ++i) {
      const double tb = t0 + (t1 - t0) * i / steps;
      const std::complex<double> fb = f(tb);
      total += change(ta, fa, tb, fb, 0);
      ta = tb;
      fa = fb;
    }
    return total;
  }
};

}  // namespace

WindingResult rhp_zeros_of_one_plus(const LoopAtS& loop_at_s, const FrequencyResponse& loop_jw,
                                    double w_lo_rad_s, double w_hi_rad_s) {
  return rhp_zeros_of_one_plus(loop_at_s, loop_jw, {}, {}, w_lo_rad_s, w_hi_rad_s);
}

WindingResult rhp_zeros_of_one_plus(const LoopAtS& loop_at_s, const FrequencyResponse& loop_jw,
                                    std::span<const double> w,
                                    std::span<const std::complex<double>> loop_w,
                                    double w_lo_rad_s, double w_hi_rad_s) {
  WindingResult r;
  r.w_lo_rad_s = w_lo_rad_s;
  double w_hi = std::max(w_hi_rad_s, 10.0 * w_lo_rad_s);
  if (!w.empty()) w_hi = std::max(w_hi, w.back());
  for (int i = 0; i < 12 && std::abs(loop_jw(w_hi)) >= 1e-2; ++i) w_hi *= 10.0;
  r.w_hi_rad_s = w_hi;

  const std::function<std::complex<double>(double)> on_arc = [&](double theta) {
    return 1.0 + loop_at_s(std::polar(w_lo_rad_s, theta));
  };
  const std::function<std::complex<double>(double)> on_axis = [&](double u) {
    return 1.0 + loop_jw(std::exp(u));
  };
  Walker arc{on_arc};
  Walker axis{on_axis};
  const auto steps = [](double ua, double ub) {
    return std::max(1, static_cast<int>(std::ceil((ub - ua) / std::log(10.0) * 8)));
  };
  double total = arc.along(0.0, std::numbers::pi / 2.0, 8);
  const double u_lo = std::log(w_lo_rad_s), u_hi = std::log(w_hi);
  if (w.empty() || !(w.front() > w_lo_rad_s) || !(w.back() <= w_hi)) {
    total += axis.along(u_lo, u_hi, steps(u_lo, u_hi));
  } else {
    const double u_first = std::log(w.front()), u_last = std::log(w.back());
    total += axis.along(u_lo, u_first, steps(u_lo, u_first));
    double ua = u_first;
    std::complex<double> fa = 1.0 + loop_w[0];
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double ub = std::log(w[i]);
      const std::complex<double> fb = 1.0 + loop_w[i];
      total += axis.change(ua, fa, ub, fb, 0);
      ua = ub;
      fa = fb;
    }
    if (u_hi > u_last) total += axis.along(u_last, u_hi, steps(u_last, u_hi));
  }
  r.phase_change_rad = total;
  r.resolved = arc.resolved && axis.resolved;
  r.finite = arc.finite && axis.finite;
  r.rhp_zero_count = static_cast<int>(std::lround(-total / std::numbers::pi));
  return r;
}

}  // namespace fopid::design
