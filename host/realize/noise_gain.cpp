#include "host/realize/noise_gain.hpp"

#include <cmath>

#include "host/design/golden_section.hpp"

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

  // The peak of |C| is the minimum of -|C| (negation is exact: the same probes as a maximum search).
  const auto minus_gain = [&c](double u) { return -std::abs(c(std::exp(u))); };
  const design::GoldenSectionResult r = design::golden_section_min(minus_gain, std::log(left), std::log(right), 24);
  const double g = -r.value;
  if (g > best.max_gain) best = {g, std::exp(r.x)};
  return best;
}

}  // namespace fopid::realize
