// Measurement-noise gain of the realised controller, checked against the closed form at Nyquist:
// Tustin maps z = -1 to s = infinity, where the integrator vanishes, the roll-off derivative
// s wr / (s + wr) tends to wr and each FOMCON Oustaloup factor s^f tends to its high-frequency
// gain wh^f (the product of (s + zk)/(s + pk) tends to 1). Hence |C(-1)| = Kp + Kd wr wh^(mu - 1)
// for mu >= 1, and the gain rises monotonically to Nyquist (every factor has phase lead).
#include "host/realize/evaluate_discrete.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "paper_designs.hpp"

using namespace fopid;

namespace {

design::EvalOptions acceptance_options() {
  design::EvalOptions o;
  o.approx = realize::test::acceptance_approx();
  o.stability = false;
  return o;
}

}  // namespace

TEST(NoiseGain, ClosedFormAtNyquistForPidAndFopid) {
  struct Case {
    const char* id;
    design::FopidGains g;
    double ts_s, rolloff_rad_s;
  };
  const Case cases[] = {
      {"B2 PID", {0.077937, 0.026848, 0.40557, 1.0, 1.0}, 1e-3, 0.0},
      {"B2 PID wr 300", {0.077937, 0.026848, 0.40557, 1.0, 1.0}, 1e-3, 300.0},
      {"B1", realize::test::b1().gains, 1e-3, 0.0},
      {"C1", realize::test::c1().gains, 1e-4, 0.0},
      {"C1 wr 500", realize::test::c1().gains, 1e-3, 500.0},
  };
  for (const auto& c : cases) {
    realize::DiscreteOptions d;
    d.ts_s = c.ts_s;
    d.rolloff_rad_s = c.rolloff_rad_s;
    d.accuracy = false;
    const auto o = acceptance_options();
    const auto ev = realize::evaluate_discrete(c.g, {}, o, d);
    const double wh = o.approx.wh_rad_s;
    // The documented default roll-off: min(wh, 1/Ts).
    const double wr = c.rolloff_rad_s > 0.0 ? c.rolloff_rad_s : std::min(wh, 1.0 / c.ts_s);
    const double expected = c.g.kp + c.g.kd * wr * std::pow(wh, c.g.mu - 1.0);
    EXPECT_NEAR(ev.noise_gain.max_gain, expected, 1e-7 * expected) << c.id;
    EXPECT_DOUBLE_EQ(ev.noise_gain.at_rad_s, std::numbers::pi / c.ts_s) << c.id;
  }
}
