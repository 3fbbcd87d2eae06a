#pragma once
// Measurement-noise gain of the realised controller: the peak of |C(e^{jwTs})| for w in
// [w_from, pi/Ts], w_from = the sampled loop's gain crossover (or wb when it has none). It is the
// command change, in pu, per pu of measurement change at those frequencies: one LSB of the
// measured voltage (e.g. 1e-4 pu) moves the command by up to max_gain * LSB from one sample to
// the next. A FOPID with mu near 2 reaches 1e4 to 1e6.
//
// Method: |C| is taken at w_from, at Nyquist and at every point of the analysis grid in between
// (the grid the margins use, 20 points per decade by default); when the largest of those is an
// interior grid point, golden-section search on ln w between its neighbours refines it (24 steps,
// bracket shrunk to 1e-5 of two grid steps: relative error of the peak below 1e-9, the peak being
// flat). Two maxima closer than one grid step can be merged into the larger one; the controller's
// corners are 0.45 decade apart for N = 5 (Oustaloup ratio (wh/wb)^(1/(2N+1))), so none are.
#include <complex>
#include <span>

#include "host/design/loop_analysis.hpp"

namespace fopid::realize {

struct NoiseGain {
  double max_gain = 0.0;  // pu of command per pu of measurement
  double at_rad_s = 0.0;
};

// c_w holds C at the ascending grid w; c evaluates C anywhere (endpoints and refinement).
NoiseGain noise_gain_peak(const design::FrequencyResponse& c, std::span<const double> w,
                          std::span<const std::complex<double>> c_w, double w_from_rad_s,
                          double nyquist_rad_s);

}  // namespace fopid::realize
