// The step metrics of the SIL runs over vcan against the continuous-time prediction of the design
// core (host/design: Oustaloup N = 5 over [1e-2, 1e3] rad/s, closed-loop state space, exact
// step by matrix exponentials), computed here from the paper's gains alone.
//
// Runs compared: hil/scenarios/b1_step_dmeas.json (B1 FOPID) and b2_step_dmeas.json (B2 PID),
// float32, Ts = 1 ms, derivative on the measurement, unit step at 0.1 s, 30 s. With the
// derivative on the error, the set-point step reaches Kd s^mu: the continuous prediction then
// contains an impulse (B1: a kick of ~1e5 pu in discrete time) that no field limit lets through,
// so those runs (b1_step, b2_step) are checked against the in-process discrete simulation
// instead (test_sil_results). With the derivative on the measurement, the set-point enters only
// through P and I: the prediction is the response of x' = A x + b_ref r from rest, no kick.
//
// What separates the runs from the prediction, and the tolerances it justifies:
//   - sampling with zero-order hold and one period of command delay: about 1.5 Ts = 1.5 ms of
//     dead time, 4 degrees of phase at B1's 48 rad/s crossover; shifts times by ~1.5 ms and
//     raises the overshoot slightly;
//   - Tustin discretisation (frequency warping near 1/Ts) and the realisation's derivative
//     roll-off at wr = 1e3 rad/s (the continuous design has none): a further ~3 degrees at 48 rad/s;
//   - the field limits +-5 pu (not reached in these runs: asserted) and the 2^-22 pu measurement,
//     0.001 pu command quantisation (both far below the tolerances);
//   - float32 arithmetic of the cascade (relative ~1e-7 per operation).
// Tolerances: overshoot within 1 percentage point; 10-90 % rise time within 2 % + 3 ms (two
// periods of the 1.5 ms dead time); steady-state error within 1e-3 pu; 2 % settling time within
// 5 %: the responses approach the final value along a slow tail (poles near the Oustaloup band
// edge, 1e-2 rad/s) where a small level difference moves the last exit from the band by seconds.
// Measured (hil/README.md): 0.10 / 0.09 points, 0.3 / 0.5 ms, 0.2 % / 0.1 %, < 2e-5 pu.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include "host/design/closed_loop.hpp"
#include "host/design/controller.hpp"
#include "tests/host/realize/paper_designs.hpp"
#include "host/design/plant.hpp"
#include "host/design/step_response.hpp"
#include "tests/hil/support/run_command.hpp"

namespace {

namespace fd = fopid::design;
using fopid::hil::test::read_text;

const std::string kSil = FOPID_SIL_DIR;

constexpr double kStepTime_s = 0.1;
constexpr double kDuration_s = 30.0;

struct Prediction {
  fd::StepMetrics m;
  double ss_error_window = 0.0;  // 1 - mean(y) over the last 10 % of the run's window
};

Prediction predict(const fd::FopidGains& g) {
  const fd::ApproxOptions approx = fopid::realize::test::acceptance_approx();
  const auto model = fd::closed_loop_model(fd::build_controller(g, approx), fd::AvrPlantParams{});
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(model.a.rows());
  // The run's window after the step: samples at 0.1 s .. 29.999 s.
  const double window = kDuration_s - 1e-3 - kStepTime_s;
  fd::StepOptions opt;
  opt.horizon_s = window;
  Prediction p;
  p.m = fd::step_metrics(model.a, model.b_ref, model.c_terminal, x0, opt);
  // y(t) = c (x_ss + e^(A t) (x0 - x_ss)), averaged as the SIL metric does over the last 10 %.
  const Eigen::VectorXd xss = -model.a.partialPivLu().solve(model.b_ref);
  double sum = 0.0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double t = window * (0.9 + 0.1 * (i + 0.5) / n);
    const Eigen::MatrixXd ea = (model.a * t).exp();
    sum += model.c_terminal.dot(xss + ea * (x0 - xss));
  }
  p.ss_error_window = 1.0 - sum / n;
  return p;
}

void compare(const char* run, const fd::FopidGains& g) {
  const auto j = nlohmann::json::parse(read_text(kSil + "/runs/" + run + "/metrics.json"), nullptr, false);
  ASSERT_TRUE(j.is_object() && j["step"].is_object()) << run;
  const auto& s = j["step"];
  const Prediction p = predict(g);
  const double os = s["overshoot_pct"].get<double>(), rise = s["rise_time_s"].get<double>();
  const double settle = s["settling_time_s"].get<double>(), sse = s["ss_error_pu"].get<double>();
  std::printf("%s: overshoot %.3f %% (predicted %.3f), rise %.4f s (%.4f), settling %.3f s (%.3f), "
              "ss error %.2e pu (%.2e)\n",
              run, os, p.m.overshoot_pct, rise, p.m.rise_time_s, settle, p.m.settling_time_s, sse, p.ss_error_window);
  testing::Test::RecordProperty("overshoot_pct", std::to_string(os));
  testing::Test::RecordProperty("overshoot_pct_predicted", std::to_string(p.m.overshoot_pct));
  testing::Test::RecordProperty("rise_time_s", std::to_string(rise));
  testing::Test::RecordProperty("rise_time_s_predicted", std::to_string(p.m.rise_time_s));
  testing::Test::RecordProperty("settling_time_s", std::to_string(settle));
  testing::Test::RecordProperty("settling_time_s_predicted", std::to_string(p.m.settling_time_s));
  EXPECT_NEAR(os, p.m.overshoot_pct, 1.0) << run << ": overshoot, percentage points";
  EXPECT_NEAR(rise, p.m.rise_time_s, 0.02 * p.m.rise_time_s + 3e-3) << run << ": 10-90 % rise time";
  ASSERT_GT(p.m.settling_time_s, 0.0) << run << ": the prediction must leave the band";
  ASSERT_LT(p.m.settling_time_s, 0.95 * (kDuration_s - kStepTime_s)) << run << ": window too short to settle";
  EXPECT_NEAR(settle, p.m.settling_time_s, 0.05 * p.m.settling_time_s) << run << ": 2 % settling time";
  EXPECT_NEAR(sse, p.ss_error_window, 1e-3) << run << ": steady-state error";
  // The linear prediction holds only if the run never touched the field limits.
  EXPECT_LT(j["field_cmd_pu"]["max"].get<double>(), 5.0) << run;
  EXPECT_GT(j["field_cmd_pu"]["min"].get<double>(), -5.0) << run;
}

TEST(SilPrediction, B1FopidStepMatchesTheContinuousLoop) {
  compare("b1_step_dmeas", {0.963224, 0.359946, 0.281638, 0.549116, 1.830795});
}
TEST(SilPrediction, B2PidStepMatchesTheContinuousLoop) {
  compare("b2_step_dmeas", {0.077937, 0.026848, 0.40557, 1.0, 1.0});
}

}  // namespace
