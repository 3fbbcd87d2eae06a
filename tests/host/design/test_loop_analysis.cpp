// Margins against closed-form values of simple loops and the published controller = 1 AVR loop.
#include "host/design/loop_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "host/design/evaluate.hpp"

namespace fd = fopid::design;
using cd = std::complex<double>;

TEST(LoopMargins, IntegratorPlusLagClosedForm) {
  // L = 1 / (s (s + 1)): w^2 (w^2 + 1) = 1  ->  w^2 = (sqrt 5 - 1) / 2, PM = 90 - atan(w)
  const auto l = [](double w) { const cd s{0.0, w}; return 1.0 / (s * (s + 1.0)); };
  const fd::LoopMargins m = fd::loop_margins(l);
  const double wc = std::sqrt((std::sqrt(5.0) - 1.0) / 2.0);
  ASSERT_EQ(m.gain_crossovers.size(), 1u);
  EXPECT_NEAR(m.wgc_rad_s, wc, 1e-9 * wc);
  EXPECT_NEAR(m.pm_deg, 90.0 - std::atan(wc) * 180.0 / std::numbers::pi, 1e-7);
  EXPECT_TRUE(m.phase_crossovers.empty());
  EXPECT_TRUE(std::isinf(m.gm_db));
}

TEST(LoopMargins, ThirdOrderLagPhaseCrossover) {
  // L = K / (s + 1)^3: phase -180 at w = sqrt 3 where |L| = K / 8
  for (double k : {2.0, 5.0, 12.0}) {
    const auto l = [k](double w) { const cd s{0.0, w}; return k / ((s + 1.0) * (s + 1.0) * (s + 1.0)); };
    const fd::LoopMargins m = fd::loop_margins(l);
    ASSERT_EQ(m.phase_crossovers.size(), 1u);
    EXPECT_NEAR(m.wpc_rad_s, std::sqrt(3.0), 1e-9 * std::sqrt(3.0));
    EXPECT_NEAR(m.gm_db, 20.0 * std::log10(8.0 / k), 1e-8);
    // gain crossover: (1 + w^2)^(3/2) = K
    const double wc = std::sqrt(std::pow(k, 2.0 / 3.0) - 1.0);
    EXPECT_NEAR(m.wgc_rad_s, wc, 1e-9 * wc);
  }
}

TEST(LoopMargins, SeveralCrossingsAreAllFound) {
  // |L| dips below 1 between two resonances: four gain crossovers
  const auto l = [](double w) {
    const cd s{0.0, w};
    return 30.0 * (s * s + 0.2 * s + 1.0) / (s * (s + 0.05) * (s * s + 0.02 * s + 16.0)) * 0.1;
  };
  const fd::LoopMargins m = fd::loop_margins(l);
  // independent count: sign changes of log|L| on a very fine grid
  int changes = 0;
  double prev = std::log(std::abs(l(1e-3)));
  for (int i = 1; i <= 800000; ++i) {
    const double w = 1e-3 * std::pow(10.0, 8.0 * i / 800000.0);
    const double v = std::log(std::abs(l(w)));
    if ((v < 0) != (prev < 0)) ++changes;
    prev = v;
  }
  EXPECT_EQ(static_cast<int>(m.gain_crossovers.size()), changes);
  EXPECT_GE(changes, 3);
  for (const auto& c : m.gain_crossovers) EXPECT_NEAR(std::abs(l(c.w_rad_s)), 1.0, 1e-9);
}

// A band-pass g (2 zeta w0 s) / (s^2 + 2 zeta w0 s + w0^2) peaks at exactly g with phase 0 at w0.
// With w0 midway (on ln w) between two samples of the default grid and g just above 1, every
// sample is below 0 dB: the two crossings lie between neighbouring samples. They are where
// x - 1/x = +-2 zeta sqrt(g^2 - 1), x = w / w0, with phase 90 - atan2(2 zeta x, 1 - x^2).
struct HiddenBump {
  double g, zeta = 0.5;
  double w0 = 10.0 * std::pow(10.0, 0.025);  // between the samples at 10 and 10^1.05 rad/s
  cd operator()(double w) const {
    const cd s{0.0, w};
    return g * 2.0 * zeta * w0 * s / (s * s + 2.0 * zeta * w0 * s + w0 * w0);
  }
  double crossing(double sign) const {
    const double d = sign * 2.0 * zeta * std::sqrt(g * g - 1.0);
    return w0 * 0.5 * (d + std::sqrt(d * d + 4.0));
  }
  double pm_deg(double w) const {
    const double x = w / w0;
    return 180.0 + 90.0 - std::atan2(2.0 * zeta * x, 1.0 - x * x) * 180.0 / std::numbers::pi;
  }
};

double largest_sample(const fd::FrequencyResponse& f) {
  double best = 0.0;
  for (const double w : fd::log_grid({})) best = std::max(best, std::abs(f(w)));
  return best;
}

// Margins that hold exactly the bump's two crossings (of the bump or of its inverse).
void expect_the_bumps_crossings(const fd::LoopMargins& m, const HiddenBump& bump) {
  ASSERT_EQ(m.gain_crossovers.size(), 2u);
  const double lo = bump.crossing(-1.0), hi = bump.crossing(1.0);
  EXPECT_NEAR(m.gain_crossovers[0].w_rad_s, lo, 1e-9 * lo);
  EXPECT_NEAR(m.gain_crossovers[1].w_rad_s, hi, 1e-9 * hi);
  EXPECT_NEAR(m.wgc_rad_s, hi, 1e-9 * hi);
}

TEST(LoopMargins, APairOfCrossingsBetweenTwoSamplesIsFound) {
  const HiddenBump bump{1.002};
  ASSERT_LT(largest_sample(bump), 1.0) << "the pair must be hidden from the grid for this test to mean anything";
  const fd::LoopMargins m = fd::loop_margins(bump);
  expect_the_bumps_crossings(m, bump);
  ASSERT_EQ(m.gain_crossovers.size(), 2u);
  const double lo = bump.crossing(-1.0), hi = bump.crossing(1.0);
  // PM wraps into (-180, 180]: just above w0 the phase is slightly negative, PM just below 180.
  EXPECT_NEAR(m.pm_deg, bump.pm_deg(hi), 1e-6);
  EXPECT_NEAR(m.gain_crossovers[0].pm_deg, bump.pm_deg(lo) - 360.0, 1e-6);
}

TEST(LoopMargins, APairOfCrossingsBetweenTwoSamplesAboveUnityIsFound) {
  // 1 / bump dips below 0 dB between samples above it: the same two crossings.
  const HiddenBump bump{1.002};
  const auto dip = [&bump](double w) { return 1.0 / bump(w); };
  ASSERT_LT(largest_sample(bump), 1.0) << "every sample of the dip must be above 0 dB";
  expect_the_bumps_crossings(fd::loop_margins(dip), bump);
}

TEST(LoopMargins, ABumpThatStaysBelowUnityHasNoCrossing) {
  for (const double g : {0.999, 0.6, 0.1}) {
    const fd::LoopMargins m = fd::loop_margins(HiddenBump{g});
    EXPECT_TRUE(m.gain_crossovers.empty()) << g;
    EXPECT_TRUE(std::isnan(m.wgc_rad_s)) << g;
  }
}

TEST(SensitivityPeak, MatchesDenseSearch) {
  const auto l = [](double w) { const cd s{0.0, w}; return 4.0 / ((s + 1.0) * (s + 1.0) * (s + 1.0)); };
  const fd::SensitivityPeak sp = fd::sensitivity_peak(l);
  double best = 0.0;
  for (int i = 0; i <= 2000000; ++i) {
    const double w = 0.1 * std::pow(100.0, i / 2000000.0);
    best = std::max(best, 1.0 / std::abs(1.0 + l(w)));
  }
  EXPECT_NEAR(sp.ms, best, 1e-9 * best);
}

TEST(LoopMargins, AvrWithUnitController) {
  // reference page: L S crosses at 4.403 rad/s, 16.10 deg, phase crossover 5.767 rad/s, 4.618 dB;
  // G_eff 4.431 rad/s, 15.81 deg, 5.917 rad/s, 5.076 dB.
  const fd::ControllerModel one = fd::build_controller({1.0, 0.0, 0.0, 1.0, 1.0}, {});
  const fd::AvrPlantParams plant;
  struct Case {
    fd::LoopKind loop;
    double wgc, pm, wpc, gm;
  };
  for (const Case& c : {Case{fd::LoopKind::sensor, 4.403, 16.10, 5.767, 4.618},
                        Case{fd::LoopKind::effective, 4.431, 15.81, 5.917, 5.076}}) {
    const auto f = [&](double w) { return fd::loop_response(one, plant, c.loop, w); };
    const fd::LoopMargins m = fd::loop_margins(f);
    EXPECT_NEAR(m.wgc_rad_s, c.wgc, 1e-3 * c.wgc) << fd::to_string(c.loop);
    EXPECT_NEAR(m.pm_deg, c.pm, 1e-3 * c.pm) << fd::to_string(c.loop);
    EXPECT_NEAR(m.wpc_rad_s, c.wpc, 1e-3 * c.wpc) << fd::to_string(c.loop);
    EXPECT_NEAR(m.gm_db, c.gm, 1e-3 * c.gm) << fd::to_string(c.loop);
  }
}
