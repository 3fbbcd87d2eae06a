#pragma once
// Closed-loop stability of loops that have no finite state-space model (exact s^alpha), by the
// argument principle on the principal Riemann sheet.
//
// f(s) = 1 + L(s) is followed along the real segment's end s = w_lo, the quarter circle
// |s| = w_lo up to j w_lo, then the imaginary axis up to j w_hi, with the phase unwrapped by
// bisecting every step whose phase change exceeds 0.3 rad. For a loop that is real and positive
// on the positive real axis (true for the AVR loop: all gains >= 0) and small on |s| = w_hi, the
// conjugate symmetry of f gives the number of zeros of f in {w_lo < |s| < w_hi, Re s > 0} as
//   Z = -(total unwrapped phase change) / pi.
// w_hi is raised by decades until |L(j w_hi)| < 1e-2. Zeros with |s| < w_lo are not counted;
// near s = 0 the integral term dominates, so none exist there for ki > 0, lambda > 0.
#include <complex>
#include <functional>
#include <span>

#include "host/design/loop_analysis.hpp"

namespace fopid::design {

using LoopAtS = std::function<std::complex<double>(std::complex<double> s)>;

struct WindingResult {
  int rhp_zero_count = 0;
  double w_lo_rad_s = 0.0;
  double w_hi_rad_s = 0.0;
  double phase_change_rad = 0.0;
  bool resolved = true;  // false when the bisection hit its depth limit (f ~ 0 on the path)
  bool finite = true;    // false when f was not finite somewhere on the path (then not resolved)
};

WindingResult rhp_zeros_of_one_plus(const LoopAtS& loop_at_s, const FrequencyResponse& loop_jw,
                                    double w_lo_rad_s = 1e-6, double w_hi_rad_s = 1e3);

// Same, reusing L(j w) already sampled at ascending w inside [w_lo, w_hi] (the analysis grid);
// the path between and beyond the samples is filled in and bisected exactly as above.
WindingResult rhp_zeros_of_one_plus(const LoopAtS& loop_at_s, const FrequencyResponse& loop_jw,
                                    std::span<const double> w,
                                    std::span<const std::complex<double>> loop_w,
                                    double w_lo_rad_s = 1e-6, double w_hi_rad_s = 1e3);

}  // namespace fopid::design
