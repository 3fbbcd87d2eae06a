#include "host/realize/noise_gain.hpp"

#include <cmath>

namespace fopid::realize {

NoiseGain noise_gain_peak(const design::FrequencyResponse& c, std::span<const double> w,
                          std::span<const std::complex<double>> c_w, double w_from, double nyquist) {
  // Candidates in ascending frequency: w_from, the grid strictly inside (w_from, nyquist), nyquist.
  NoiseGain best{std::abs(c(w_from)), w_from};
  double prev_w = w_from;  // left neighbour of the current best, for the refinement bracket
  double left = w_from, right = nyquist;
  bool interior = false;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!(w[i] > w_from) || !(w[i] < nyquist)) continue;
    const double g = std::abs(c_w[i]);
    if (g > best.max_gain) {
      best = {g, w[i]};
      left = prev_w;
      interior = true;
      right = nyquist;
      for (std::size_t j = i + 1; j < w.size(); ++j) {
        if (w[j] < nyquist) {
          right = w[j];
          break;
        }
      }
    }
    prev_w = w[i];
  }
  const double g_nyq = std::abs(c(nyquist));
  if (g_nyq > best.max_gain) return {g_nyq, nyquist};
  if (!interior) return best;

  const auto gain = [&c](double u) { return std::abs(c(std::exp(u))); };
  constexpr double kInvPhi = 0.6180339887498949;
  double a = std::log(left), b = std::log(right);
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  double f1 = gain(x1), f2 = gain(x2);
  for (int k = 0; k < 24; ++k) {
    if (f1 > f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - kInvPhi * (b - a);
      f1 = gain(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + kInvPhi * (b - a);
      f2 = gain(x2);
    }
  }
  const double u = f1 > f2 ? x1 : x2, g = std::max(f1, f2);
  if (g > best.max_gain) best = {g, std::exp(u)};
  return best;
}

}  // namespace fopid::realize
