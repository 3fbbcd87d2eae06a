// The noise-gain peak against brute force: |C(e^{jwTs})| of the realised controller on a dense
// logarithmic grid (4000 points per decade) over [w_from, pi/Ts], for random FOPID and PID
// designs, where the peak is at Nyquist, at w_from or in between.
#include "host/realize/noise_gain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "host/realize/evaluate_discrete.hpp"
#include "paper_designs.hpp"

using namespace fopid;

TEST(NoiseGainPeak, AgreesWithADenseGridOnRandomDesigns) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> gain(0.0, 10.0), lambda(0.0, 1.0), mu(0.0, 1.999), wf(0.1, 300.0);
  const double ts_s = 1e-3, nyquist = std::numbers::pi / ts_s;
  int interior = 0;
  for (int i = 0; i < 200; ++i) {
    const design::FopidGains g{gain(gen), gain(gen), gain(gen), lambda(gen), mu(gen)};
    const double w_from = wf(gen);
    const auto model = design::build_controller(g, realize::test::acceptance_approx());
    realize::DiscretizeOptions dopt;
    dopt.ts_s = ts_s;
    dopt.method = realize::Method::tustin;
    const auto rc = realize::discretize(realize::from_design(model, 0.0, ts_s), dopt);
    const design::FrequencyResponse c = [&](double w) { return realize::response(rc, w); };
    design::LogGrid grid;
    grid.w_max_rad_s = 0.999 * nyquist;
    const auto w = design::log_grid(grid);
    std::vector<std::complex<double>> cw(w.size());
    for (std::size_t k = 0; k < w.size(); ++k) cw[k] = c(w[k]);
    const realize::NoiseGain ng = realize::noise_gain_peak(c, w, cw, w_from, nyquist);

    const int n = static_cast<int>(4000 * std::log10(nyquist / w_from));
    double brute = 0.0, brute_w = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double x = w_from * std::pow(nyquist / w_from, static_cast<double>(k) / n);
      const double a = std::abs(c(x));
      if (a > brute) {
        brute = a;
        brute_w = x;
      }
    }
    // The dense grid can only underestimate the peak; its own error at 4000 points per decade is
    // below 1e-7 relative for these smooth responses.
    EXPECT_GE(ng.max_gain, brute * (1.0 - 1e-12)) << "design " << i;
    EXPECT_LE(ng.max_gain, brute * (1.0 + 1e-7)) << "design " << i;
    EXPECT_NEAR(std::abs(c(ng.at_rad_s)), ng.max_gain, 1e-12 * ng.max_gain) << "design " << i;
    if (brute_w > 1.01 * w_from && brute_w < 0.99 * nyquist) ++interior;
  }
  EXPECT_GT(interior, 0);  // the realised controllers rarely peak inside; some do
}

// The refinement on a response whose interior peak is known in closed form: the second-order
// resonance F = 1 / (1 - x^2 + 2 j zeta x), x = w / w0, peaks at x = sqrt(1 - 2 zeta^2) with
// |F| = 1 / (2 zeta sqrt(1 - zeta^2)).
TEST(NoiseGainPeak, FindsTheResonancePeakOfASecondOrderResponse) {
  const double nyquist = 3141.59;
  for (const double zeta : {0.05, 0.2, 0.5}) {
    for (const double w0 : {3.7, 41.0, 800.0}) {
      const design::FrequencyResponse f = [&](double w) {
        const double x = w / w0;
        return 1.0 / std::complex<double>(1.0 - x * x, 2.0 * zeta * x);
      };
      design::LogGrid grid;
      grid.w_max_rad_s = 0.999 * nyquist;
      const auto w = design::log_grid(grid);
      std::vector<std::complex<double>> fw(w.size());
      for (std::size_t k = 0; k < w.size(); ++k) fw[k] = f(w[k]);
      const realize::NoiseGain ng = realize::noise_gain_peak(f, w, fw, 0.5, nyquist);
      const double peak = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
      EXPECT_NEAR(ng.max_gain, peak, 1e-9 * peak) << "zeta " << zeta << " w0 " << w0;
      EXPECT_NEAR(ng.at_rad_s, w0 * std::sqrt(1.0 - 2.0 * zeta * zeta), 1e-3 * w0) << "zeta " << zeta << " w0 " << w0;
    }
  }
}
