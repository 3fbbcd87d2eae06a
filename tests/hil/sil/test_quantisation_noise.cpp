// Quantisation noise gain of the emitted SIL controllers: how far one LSB of the measured voltage
// moves the field command. Measured on the float32 cascade of the coefficient file (common
// runtime, what fopid-ctrl runs) and checked against the continuous design: Tustin maps z = -1 to
// s = infinity, so |C(z = -1)| = Kp + Kd wr O(inf) with O the Oustaloup cascade of s^(mu - 1) and
// wr the derivative roll-off (host/realize default: min(wh, 1/Ts) = 1e3 rad/s).
// The DBC's voltage LSB must keep one-LSB command steps far inside the +-5 pu field range.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "common/can/avr_messages.hpp"
#include "common/runtime/controller.hpp"
#include "common/hosted/coeff_file.hpp"
#include "host/design/controller.hpp"
#include "tests/host/realize/paper_designs.hpp"
#include "host/realize/discretize.hpp"

namespace {

namespace fd = fopid::design;
namespace rt = fopid::runtime;

const std::string kCoeffs = std::string(FOPID_SIL_DIR) + "/coeffs";

struct NoiseGain {
  double nyquist_gain = 0.0;  // |C(-1)|, command pu per measurement pu at the Nyquist frequency
  double h2 = 0.0;            // sqrt(sum h[k]^2): RMS command per RMS white measurement noise
};

// Small test amplitudes keep the cascade linear (far from its +-5 pu saturation).
NoiseGain measure(const rt::Design<rt::Float32>& d) {
  NoiseGain g;
  constexpr float kAmp = 1e-6f;
  rt::Controller<rt::Float32> c(d);
  double energy = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const double u = static_cast<double>(c.step(k == 0 ? kAmp : 0.0f)) / static_cast<double>(kAmp);
    energy += u * u;
  }
  g.h2 = std::sqrt(energy);
  c.reset();
  float prev = 0.0f, u = 0.0f;
  for (int k = 0; k < 4000; ++k) {
    prev = u;
    u = c.step((k % 2 == 0) ? kAmp : -kAmp);
  }
  g.nyquist_gain = 0.5 * std::abs(static_cast<double>(u) - static_cast<double>(prev)) / static_cast<double>(kAmp);
  return g;
}

double predicted_nyquist_gain(const fd::FopidGains& gains) {
  const fd::ApproxOptions approx = fopid::realize::test::acceptance_approx();
  const auto model = fd::build_controller(gains, approx);
  // Far above the band the cascade is flat: Kd s O(s) -> Kd s O(inf); the roll-off replaces s by wr.
  const double w = 1e9;
  const double deriv_over_s = std::abs(model.at({0.0, w}) - model.kp) / w;
  return gains.kp + fopid::realize::default_rolloff_rad_s(approx.wh_rad_s, 1e-3) * deriv_over_s;
}

void check(const char* file, const fd::FopidGains& gains, double max_lsb_step_pu) {
  const fopid::hosted::CoeffFile cf = fopid::hosted::load_coeff_file(kCoeffs + "/" + file);
  std::string error;
  const NoiseGain g = measure(cf.f32.at(0));
  const double predicted = predicted_nyquist_gain(gains);
  EXPECT_NEAR(g.nyquist_gain, predicted, 0.01 * predicted) << file;
  const double lsb = static_cast<double>(fopid::can::avr::kVoltageLsb_pu);
  const double step_pu = g.nyquist_gain * lsb;
  const double rms_pu = g.h2 * lsb / std::sqrt(12.0);  // uniform rounding error, variance LSB^2 / 12
  testing::Test::RecordProperty("nyquist_gain", std::to_string(g.nyquist_gain));
  testing::Test::RecordProperty("h2_gain", std::to_string(g.h2));
  testing::Test::RecordProperty("one_lsb_command_step_pu", std::to_string(step_pu));
  testing::Test::RecordProperty("quantisation_noise_rms_pu", std::to_string(rms_pu));
  testing::Test::RecordProperty("one_lsb_step_at_1e-4_pu", std::to_string(g.nyquist_gain * 1e-4));
  std::printf("%s: |C(-1)| %.4g (predicted %.4g), H2 %.4g; one LSB (%.3g pu) -> %.3g pu, rms %.3g pu; "
              "at 1e-4 pu LSB: %.3g pu\n",
              file, g.nyquist_gain, predicted, g.h2, lsb, step_pu, rms_pu, g.nyquist_gain * 1e-4);
  EXPECT_LE(step_pu, max_lsb_step_pu) << file;
  // The H2 gain is dominated by the Nyquist region: it lies between |C(-1)| / 10 and |C(-1)|.
  EXPECT_LE(g.h2, 1.01 * g.nyquist_gain) << file;
  EXPECT_GE(g.h2, 0.1 * g.nyquist_gain) << file;
}

// Limits: 1 % of the 10 pu field span for the FOPID designs, whose derivative gain is near 1e5;
// the PID designs stay four orders below.
TEST(QuantisationNoise, B1OneLsbMovesTheCommandByLessThanOnePercentOfTheFieldSpan) {
  check("b1.json", {0.963224, 0.359946, 0.281638, 0.549116, 1.830795}, 0.1);
}
TEST(QuantisationNoise, D1OneLsbMovesTheCommandByLessThanOnePercentOfTheFieldSpan) {
  check("d1.json", {1.010187, 0.312872, 0.268934, 0.544849, 1.841675}, 0.1);
}
TEST(QuantisationNoise, B2AndD2AreFarBelow) {
  check("b2.json", {0.077937, 0.026848, 0.40557, 1.0, 1.0}, 1e-3);
  check("d2.json", {0.059836, 0.055538, 0.345352, 1.0, 1.0}, 1e-3);
}

}  // namespace
