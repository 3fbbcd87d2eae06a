#include "host/realize/discretize.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include "host/design/input_error.hpp"
#include "host/realize/discrete_options.hpp"
#include <string>

namespace fopid::realize {
namespace {

using cd = std::complex<double>;

void check_corner(double w, double ts_s, const std::string& what) {
  if (!std::isfinite(w) || !(w > 0.0)) {
    throw design::InputError(what + " must be a positive finite frequency (rad/s), got " +
                                std::to_string(w));
  }
  const double nyquist = std::numbers::pi / ts_s;
  if (w >= nyquist) {
    throw design::InputError(what + " = " + std::to_string(w) + " rad/s is at or beyond Nyquist (" +
                                std::to_string(nyquist) + " rad/s at Ts = " + std::to_string(ts_s) +
                                " s)");
  }
}

// Delta-form coefficients of the matched section (s + z)/(s + p) with its DC gain restored:
// returns {section, gain factor}.
std::pair<DeltaSection, double> matched_pair(double z, double p, double ts) {
  const double dp = -std::expm1(-p * ts);
  const double dq = -std::expm1(-z * ts);
  DeltaSection s{dp, dq / dp - 1.0, false};
  // continuous DC gain z/p, discrete DC gain dq/dp
  return {s, (z / p) / (dq / dp)};
}

// Tustin: (s + w) -> ((K + w) - (K - w) z^-1)/(1 + z^-1); the (1 + z^-1) cancel between a zero and
// a pole. (s + z)/(s + p) -> (K + z)/(K + p) * (1 - qz^-1)/(1 - pz^-1), 1 - p = 2p/(K + p).
std::pair<DeltaSection, double> tustin_pair(double z, double p, double k) {
  const double dp = 2.0 * p / (k + p);
  const double dq = 2.0 * z / (k + z);
  return {DeltaSection{dp, dq / dp - 1.0, false}, (k + z) / (k + p)};
}

}  // namespace

double default_rolloff_rad_s(double wh_rad_s, double ts_s) { return std::min(wh_rad_s, 1.0 / ts_s); }

const char* to_string(Method m) { return m == Method::matched ? "matched" : "tustin"; }

DiscreteController discretize(const ContinuousController& c, const DiscretizeOptions& opt) {
  const double ts = opt.ts_s;
  validate_sample_time(ts);
  double k_tustin = 2.0 / ts;
  if (opt.method == Method::tustin && opt.prewarp_rad_s > 0.0) {
    check_corner(opt.prewarp_rad_s, ts, "pre-warping frequency");
    k_tustin = opt.prewarp_rad_s / std::tan(opt.prewarp_rad_s * ts / 2.0);
  }
  DiscreteController out;
  out.ts_s = ts;
  out.method = opt.method;
  for (const auto& b : c.branches) {
    if (b.zero_corners_rad_s.size() != b.pole_corners_rad_s.size()) {
      throw design::InputError("branch " + b.name + ": " + std::to_string(b.zero_corners_rad_s.size()) +
                                  " zeros but " + std::to_string(b.pole_corners_rad_s.size()) + " poles");
    }
    if (!std::isfinite(b.gain)) throw design::InputError("branch " + b.name + ": gain is not finite");
    if (b.s_power < -1 || b.s_power > 1) {
      throw design::InputError("branch " + b.name + ": s^" + std::to_string(b.s_power) +
                                  " is not realisable (one integrator or one differentiator per branch)");
    }
    if ((b.kind == BranchKind::integral) != (b.s_power == -1)) {
      throw design::InputError("branch " + b.name + ": only the integral branch carries 1/s");
    }
    DiscreteBranch d;
    d.name = b.name;
    d.kind = b.kind;
    d.gain = b.gain;
    if (b.s_power == 1) {
      const double wr = b.rolloff_rad_s;
      check_corner(wr, ts, "branch " + b.name + " derivative roll-off");
      // s wr/(s + wr): a zero at s = 0 (q = 1, c = -1) and the roll-off pole. It goes FIRST in
      // the cascade: the signal after it is the (small) change of the error, so the rounding of
      // every later section is relative to that, not to the error itself; with the
      // differentiator last, float32 rounding of O(1) signals times the derivative's high-
      // frequency gain (Kd wh^mu ~ 3e5 for C1) would reach 1e-2 pu.
      if (opt.method == Method::matched) {
        const double dp = -std::expm1(-wr * ts);
        d.sections.push_back(DeltaSection{dp, -1.0, false});
        d.gain *= dp / ts;  // low-frequency asymptote jw Ts / dp of the section, made jw
      } else {
        if (wr >= k_tustin) throw design::InputError("derivative roll-off above the Tustin constant K");
        d.sections.push_back(DeltaSection{2.0 * wr / (k_tustin + wr), -1.0, false});
        d.gain *= wr * k_tustin / (k_tustin + wr);
      }
    } else if (b.rolloff_rad_s != 0.0) {
      throw design::InputError("branch " + b.name + ": a roll-off pole is only meaningful with s");
    }
    for (std::size_t k = 0; k < b.zero_corners_rad_s.size(); ++k) {
      const double z = b.zero_corners_rad_s[k], p = b.pole_corners_rad_s[k];
      check_corner(z, ts, "branch " + b.name + " zero");
      check_corner(p, ts, "branch " + b.name + " pole");
      if (opt.method == Method::tustin && (z >= k_tustin || p >= k_tustin)) {
        throw design::InputError("branch " + b.name + ": a corner above the Tustin constant K = " +
                                    std::to_string(k_tustin) + " rad/s maps to a negative pole");
      }
      const auto [sec, g] = opt.method == Method::matched ? matched_pair(z, p, ts) : tustin_pair(z, p, k_tustin);
      d.sections.push_back(sec);
      d.gain *= g;
    }
    if (b.s_power == -1) {
      d.sections.push_back(DeltaSection{0.0, 0.0, true});
      d.gain *= opt.method == Method::matched ? ts / 2.0 : 1.0 / k_tustin;
    }
    out.branches.push_back(std::move(d));
  }
  return out;
}

std::complex<double> response(const ContinuousBranch& b, double w) {
  const cd s(0.0, w);
  cd h(b.gain, 0.0);
  for (std::size_t k = 0; k < b.zero_corners_rad_s.size(); ++k) {
    h *= (s + b.zero_corners_rad_s[k]) / (s + b.pole_corners_rad_s[k]);
  }
  if (b.s_power == -1) h /= s;
  if (b.s_power == 1) h *= s * b.rolloff_rad_s / (s + b.rolloff_rad_s);
  return h;
}

std::complex<double> response(const ContinuousController& c, double w) {
  cd h{};
  for (const auto& b : c.branches) h += response(b, w);
  return h;
}

std::complex<double> response(const DeltaSection& s, double w, double ts) {
  const double th = w * ts;
  const double sh = std::sin(th / 2.0);
  const cd one_minus_zinv(2.0 * sh * sh, std::sin(th));  // 1 - e^{-j th}
  const cd zinv = std::polar(1.0, -th);
  if (s.integrator) return (1.0 + zinv) / one_minus_zinv;
  const double dq = s.dp * (1.0 + s.c);
  return (one_minus_zinv + dq * zinv) / (one_minus_zinv + s.dp * zinv);
}

std::complex<double> response(const DiscreteBranch& b, double w, double ts) {
  cd h(b.gain, 0.0);
  for (const auto& s : b.sections) h *= response(s, w, ts);
  return h;
}

std::complex<double> response(const DiscreteController& c, double w) {
  cd h{};
  for (const auto& b : c.branches) h += response(b, w, c.ts_s);
  return h;
}

NumDen num_den(const DeltaSection& s) {
  if (s.integrator) return {{1.0, 1.0}, {1.0, -1.0}};
  return {{1.0, -(1.0 - s.dp * (1.0 + s.c))}, {1.0, -(1.0 - s.dp)}};
}

}  // namespace fopid::realize
