#pragma once
// Margins of any loop given as a frequency response w -> F(j w): continuous models, or sampled
// ones evaluated at z = exp(j w Ts) by the realisation layer.
//
// Method: F is sampled on a logarithmic grid; every sign change of ln|F| (gain crossover) and of
// arg(-F) away from a +-180 degree wrap (phase crossover) brackets one crossing, which is then
// refined by Brent's method on u = ln w to |du| <= 1e-10 (1e-10 relative in w). A pair of gain
// crossings between neighbouring samples (|F| peaking just above 0 dB between two samples below
// it, as where a design gains a crossover) is found by refining each local extremum of |F|
// within 6 dB of 0 dB; two phase crossings closer together than one grid step
// (1/points_per_decade decade) can still be missed.
#include <complex>
#include <functional>
#include <span>
#include <vector>

namespace fopid::design {

using FrequencyResponse = std::function<std::complex<double>(double w_rad_s)>;

struct LogGrid {
  double w_min_rad_s = 1e-3;
  double w_max_rad_s = 1e5;
  int points_per_decade = 20;
};

std::vector<double> log_grid(const LogGrid& grid);

struct GainCrossover {
  double w_rad_s;
  double pm_deg;  // 180 + arg F, wrapped to (-180, 180]
};

struct PhaseCrossover {
  double w_rad_s;
  double gm_db;  // -20 log10 |F|
};

struct LoopMargins {
  std::vector<GainCrossover> gain_crossovers;    // ascending frequency
  std::vector<PhaseCrossover> phase_crossovers;  // ascending frequency
  // The paper's J1/J2: the highest-frequency gain crossover and its phase margin (NaN if none).
  double wgc_rad_s;
  double pm_deg;
  // The phase crossover with the smallest |gain margin| (the one closest to instability in either
  // direction, as MATLAB's margin reports it); NaN / +inf when the phase never reaches -180.
  double wpc_rad_s;
  double gm_db;
  double min_pm_deg;  // minimum phase margin over all gain crossovers (NaN if none)
};

LoopMargins loop_margins(const FrequencyResponse& f, const LogGrid& grid = {});
// Same, with F already sampled at w (ascending); f is only called to refine brackets.
LoopMargins loop_margins(const FrequencyResponse& f, std::span<const double> w,
                         std::span<const std::complex<double>> fw);

// Ms = max_w 1 / |1 + L(j w)|, grid maximum refined by golden-section search on ln w.
struct SensitivityPeak {
  double ms;
  double w_rad_s;
};
SensitivityPeak sensitivity_peak(const FrequencyResponse& loop, const LogGrid& grid = {});
SensitivityPeak sensitivity_peak(const FrequencyResponse& loop, std::span<const double> w,
                                 std::span<const std::complex<double>> loop_w);

// Brent's root finder on [a, b] with g(a) g(b) <= 0; returns x with |x - root| <= tol.
double brent_root(const std::function<double(double)>& g, double a, double b, double ga, double gb,
                  double tol);

}  // namespace fopid::design
