#include "host/design/loop_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "host/design/golden_section.hpp"

namespace fopid::design {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRad2Deg = 180.0 / std::numbers::pi;
constexpr double kUTol = 1e-10;  // tolerance on ln w

double wrap_deg(double deg) {
  double r = std::fmod(deg + 180.0, 360.0);
  if (r <= 0.0) r += 360.0;
  return r - 180.0;  // (-180, 180]
}

double log_mag(std::complex<double> v) { return 0.5 * std::log(std::norm(v)); }
double arg_neg(std::complex<double> v) { return std::atan2(-v.imag(), -v.real()); }

}  // namespace

std::vector<double> log_grid(const LogGrid& g) {
  const double decades = std::log10(g.w_max_rad_s / g.w_min_rad_s);
  const int n = std::max(2, static_cast<int>(std::ceil(decades * g.points_per_decade)) + 1);
  std::vector<double> w(static_cast<std::size_t>(n));
  const double step = decades / (n - 1);
  for (int i = 0; i < n; ++i) {
    w[static_cast<std::size_t>(i)] = g.w_min_rad_s * std::pow(10.0, step * i);
  }
  w.back() = g.w_max_rad_s;
  return w;
}

double brent_root(const std::function<double(double)>& g, double a, double b, double fa, double fb,
                  double tol) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iter = 0; iter < 200; ++iter) {
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2.0 * std::numeric_limits<double>::epsilon() * std::fabs(b) + 0.5 * tol;
    const double xm = 0.5 * (c - b);
    if (std::fabs(xm) <= tol1 || fb == 0.0) return b;
    if (std::fabs(e) >= tol1 && std::fabs(fa) > std::fabs(fb)) {
      // inverse quadratic interpolation, or secant when only two distinct points exist
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::fabs(p);
      if (2.0 * p < std::min(3.0 * xm * q - std::fabs(tol1 * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::fabs(d) > tol1 ? d : std::copysign(tol1, xm);
    fb = g(b);
  }
  return b;
}

namespace {

// f at every frequency of the grid.
std::vector<std::complex<double>> sampled(const FrequencyResponse& f, std::span<const double> w) {
  std::vector<std::complex<double>> fw(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) fw[i] = f(w[i]);
  return fw;
}

}  // namespace

LoopMargins loop_margins(const FrequencyResponse& f, const LogGrid& grid) {
  const auto w = log_grid(grid);
  return loop_margins(f, w, sampled(f, w));
}

namespace {

// A pair of gain crossings between grid points leaves no sign change: |F| peaks above 0 dB
// between two samples below it (or dips below between two above), as at a fold of the design
// space, where the pair is born. Sample i being a local extremum of |F| within kNearUnity of
// 0 dB, the extremum is refined by golden-section search on ln w over the two steps around it
// and, if it reaches 0 dB, both crossings are located. With 20 points per decade, a smooth
// extremum of ln|F| (curvature k per neper^2 on ln w) is at most k (ln 10 / 20)^2 / 8 off the
// nearest sample, so 6 dB covers curvatures up to about 400: every real pole or zero contributes
// at most 0.5, a complex pair 1 / (8 zeta^2) (zeta above 0.02).
// na, nb, nc are |F|^2 at samples i - 1, i, i + 1.
void add_hidden_pair(const FrequencyResponse& f, std::span<const double> w, std::size_t i, double na, double nb,
                     double nc, std::vector<GainCrossover>& out) {
  constexpr double kNearUnity = 0.25;  // |F|^2: 6 dB
  // Strict on the left, so that of two equal samples only the first counts.
  const bool peak = nb < 1.0 && nb >= kNearUnity && nb > na && nb >= nc;
  const bool dip = nb > 1.0 && nb <= 1.0 / kNearUnity && nb < na && nb <= nc;
  if (!peak && !dip) return;
  const double sign = peak ? -1.0 : 1.0;  // the search minimises
  const auto gain_fn = [&f](double u) { return log_mag(f(std::exp(u))); };
  const double u0 = std::log(w[i - 1]), u2 = std::log(w[i + 1]);
  // 48 steps leave 0.618^48 of two grid steps: 1e-11 on ln w.
  const GoldenSectionResult e = golden_section_min([&](double u) { return sign * gain_fn(u); }, u0, u2, 48);
  if (!(e.value < 0.0)) return;  // the extremum stays on its side of 0 dB (or is NaN)
  const double ge = sign * e.value;  // ln|F| there
  for (const auto& [ua, ub, ga, gb] : {std::array{u0, e.x, 0.5 * std::log(na), ge},
                                       std::array{e.x, u2, ge, 0.5 * std::log(nc)}}) {
    const double wc = std::exp(brent_root(gain_fn, ua, ub, ga, gb, kUTol));
    out.push_back({wc, wrap_deg(180.0 + std::arg(f(wc)) * kRad2Deg)});
  }
}

}  // namespace

LoopMargins loop_margins(const FrequencyResponse& f, std::span<const double> w,
                         std::span<const std::complex<double>> fw) {
  LoopMargins m{{}, {}, kNaN, kNaN, kNaN, kInf, kNaN};
  const auto gain_fn = [&f](double u) { return log_mag(f(std::exp(u))); };
  const auto phase_fn = [&f](double u) { return arg_neg(f(std::exp(u))); };
  const std::size_t n = w.size();
  // Bracketing uses sign tests only (|F|^2 - 1, Im F); logarithms and arguments are computed
  // for the few brackets found, because this loop runs over every grid point of every evaluation.
  // na, nb, nc: |F|^2 of samples i - 1, i and i + 1, each computed once.
  double na = n > 0 ? std::norm(fw[0]) : 0.0, nb = n > 1 ? std::norm(fw[1]) : 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const std::complex<double> a = fw[i - 1], b = fw[i];
    const double nc = i + 1 < n ? std::norm(fw[i + 1]) : kNaN;
    if (i + 1 < n) add_hidden_pair(f, w, i, na, nb, nc, m.gain_crossovers);
    if ((na < 1.0) != (nb < 1.0)) {
      const double u0 = std::log(w[i - 1]), u1 = std::log(w[i]);
      const double u = brent_root(gain_fn, u0, u1, 0.5 * std::log(na), 0.5 * std::log(nb), kUTol);
      const double wc = std::exp(u);
      m.gain_crossovers.push_back({wc, wrap_deg(180.0 + std::arg(f(wc)) * kRad2Deg)});
    }
    // arg(-F) changes sign where F crosses the real axis; only a small-step sign change (F on the
    // negative real axis) is a passage through -180 degrees, a jump of 2 pi is the positive axis.
    if ((a.imag() < 0.0) != (b.imag() < 0.0) && (a.real() < 0.0 || b.real() < 0.0)) {
      const double ha = arg_neg(a), hb = arg_neg(b);
      if ((ha < 0.0) != (hb < 0.0) && std::fabs(hb - ha) < std::numbers::pi) {
        const double u0 = std::log(w[i - 1]), u1 = std::log(w[i]);
        const double u = brent_root(phase_fn, u0, u1, ha, hb, kUTol);
        const double wp = std::exp(u);
        m.phase_crossovers.push_back({wp, -20.0 * std::log10(std::abs(f(wp)))});
      }
    }
    na = nb;
    nb = nc;
  }
  if (!m.gain_crossovers.empty()) {
    m.wgc_rad_s = m.gain_crossovers.back().w_rad_s;
    m.pm_deg = m.gain_crossovers.back().pm_deg;
    m.min_pm_deg = m.gain_crossovers.front().pm_deg;
    for (const auto& c : m.gain_crossovers) m.min_pm_deg = std::min(m.min_pm_deg, c.pm_deg);
  }
  for (const auto& c : m.phase_crossovers) {
    if (std::fabs(c.gm_db) < std::fabs(m.gm_db)) {
      m.gm_db = c.gm_db;
      m.wpc_rad_s = c.w_rad_s;
    }
  }
  return m;
}

SensitivityPeak sensitivity_peak(const FrequencyResponse& loop, const LogGrid& grid) {
  const auto w = log_grid(grid);
  return sensitivity_peak(loop, w, sampled(loop, w));
}

SensitivityPeak sensitivity_peak(const FrequencyResponse& loop, std::span<const double> w,
                                 std::span<const std::complex<double>> loop_w) {
  // minimise |1 + L|^2 over ln w
  std::size_t best = 0;
  double best_d = kInf;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double d = std::norm(1.0 + loop_w[i]);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  if (best == 0 || best + 1 == w.size()) return {1.0 / std::sqrt(best_d), w[best]};
  const auto dist = [&loop](double u) { return std::norm(1.0 + loop(std::exp(u))); };
  // 24 steps shrink the bracket by 0.618^24 = 1e-5 of two grid steps (2e-6 in ln w at 20 points
  // per decade); the peak value is then exact to ~1e-11 because the objective is flat there.
  const GoldenSectionResult r = golden_section_min(dist, std::log(w[best - 1]), std::log(w[best + 1]), 24);
  double u = r.x;
  double d = r.value;
  if (best_d < d) {
    u = std::log(w[best]);
    d = best_d;
  }
  return {1.0 / std::sqrt(d), std::exp(u)};
}

}  // namespace fopid::design
