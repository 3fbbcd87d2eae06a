// The tuner's fast deployed evaluation against the full one (evaluate_discrete: the same margins
// computed through per-section divisions, the stability verdict from the eigenvalues of the
// closed-loop matrix) on random candidates from the search box of `tune --approx discrete`.
#include "host/realize/deployed_evaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "host/design/input_error.hpp"
#include "paper_designs.hpp"

using namespace fopid;

namespace {

struct Setting {
  const char* id;
  design::ControllerKind kind;
  realize::Realization realization;
  realize::Method method;
  int delay_samples;
  design::LoopKind loop;
  int candidates;
};

void expect_close(double fast, double full, const char* what, int i) {
  if (std::isnan(full)) {
    EXPECT_TRUE(std::isnan(fast)) << what << " candidate " << i;
  } else if (std::isinf(full)) {
    EXPECT_EQ(fast, full) << what << " candidate " << i;
  } else {
    EXPECT_NEAR(fast, full, 1e-6 * std::max(1.0, std::fabs(full))) << what << " candidate " << i;
  }
}

void compare(const Setting& s) {
  design::EvalOptions o;
  o.approx = realize::test::acceptance_approx();
  o.loop = s.loop;
  o.stability = true;
  o.step = false;
  realize::DiscreteOptions d;
  d.ts_s = 1e-3;
  d.realization = s.realization;
  d.method = s.method;
  d.delay_samples = s.delay_samples;
  d.accuracy = false;
  d.scaling = {2.0, 10.0};
  d.limits = {-10.0, 10.0};
  const design::AvrPlantParams plant;
  const realize::DeployedEvaluator fast(plant, o, d);
  std::mt19937_64 gen(20261216);
  std::uniform_real_distribution<double> gain(0.0, 10.0), lambda(0.0, 1.0), mu(0.0, 1.999);
  int stable = 0, by_winding = 0, evaluated = 0;
  for (int i = 0; i < s.candidates; ++i) {
    design::FopidGains g{gain(gen), gain(gen), gain(gen), 1.0, 1.0};
    if (s.kind == design::ControllerKind::fopid) {
      g.lambda = lambda(gen);
      g.mu = mu(gen);
    }
    realize::DiscreteEvaluation full;
    try {
      full = realize::evaluate_discrete(g, plant, o, d);
    } catch (const design::InputError&) {
      EXPECT_THROW(fast.evaluate(g), design::InputError) << s.id << " candidate " << i;
      continue;
    }
    ++evaluated;
    const realize::DeployedEvaluation ev = fast.evaluate(g);
    const auto& r = ev.report, &f = full.report;
    ASSERT_EQ(r.closed_loop_stable, f.closed_loop_stable) << s.id << " candidate " << i;
    EXPECT_EQ(r.rhp_pole_count, f.rhp_pole_count) << s.id << " candidate " << i;
    expect_close(r.wgc_rad_s, f.wgc_rad_s, "wgc", i);
    expect_close(r.pm_deg, f.pm_deg, "pm", i);
    expect_close(r.wpc_rad_s, f.wpc_rad_s, "wpc", i);
    expect_close(r.gm_db, f.gm_db, "gm", i);
    expect_close(r.min_pm_deg, f.min_pm_deg, "min pm", i);
    expect_close(r.ms, f.ms, "ms", i);
    expect_close(ev.noise_gain.max_gain, full.noise_gain.max_gain, "noise gain", i);
    EXPECT_EQ(r.gain_crossovers.size(), f.gain_crossovers.size()) << s.id << " candidate " << i;
    stable += r.closed_loop_stable ? 1 : 0;
    by_winding += ev.stability_by_winding ? 1 : 0;
  }
  std::printf("%s: %d evaluated, %d stable, %d decided by the argument principle\n", s.id, evaluated, stable,
              by_winding);
  // Both verdicts must be exercised, and the argument principle (not the eigenvalue fallback) must
  // decide nearly always, or the evaluator would not be the fast path it claims to be.
  EXPECT_GT(evaluated, s.candidates / 2) << s.id;
  EXPECT_GT(stable, evaluated / 20) << s.id;
  EXPECT_LT(stable, evaluated - evaluated / 20) << s.id;
  EXPECT_GE(by_winding, evaluated - evaluated / 100) << s.id;
}

}  // namespace

TEST(DeployedEvaluator, MatchesFullEvaluationOnRandomFopidFloat32) {
  compare({"FOPID float32", design::ControllerKind::fopid, realize::Realization::float32,
           realize::Method::tustin, 1, design::LoopKind::effective, 1000});
}

TEST(DeployedEvaluator, MatchesFullEvaluationOnRandomPidFloat32) {
  compare({"PID float32", design::ControllerKind::pid, realize::Realization::float32, realize::Method::tustin,
           1, design::LoopKind::effective, 1000});
}

TEST(DeployedEvaluator, MatchesFullEvaluationOnRandomFopidQ31MatchedSensorLoop) {
  compare({"FOPID Q31 matched sensor", design::ControllerKind::fopid, realize::Realization::q31,
           realize::Method::matched, 1, design::LoopKind::sensor, 300});
}

TEST(DeployedEvaluator, MatchesFullEvaluationWithoutAndWithLongerDelay) {
  compare({"FOPID float64 no delay", design::ControllerKind::fopid, realize::Realization::float64,
           realize::Method::tustin, 0, design::LoopKind::effective, 300});
  compare({"FOPID float64 delay 3", design::ControllerKind::fopid, realize::Realization::float64,
           realize::Method::tustin, 3, design::LoopKind::effective, 300});
}

TEST(DeployedEvaluator, RejectsTheOptionsEvaluateDiscreteRejects) {
  design::EvalOptions o;
  o.approx = realize::test::acceptance_approx();
  realize::DiscreteOptions d;
  d.ts_s = 0.0;
  EXPECT_THROW(realize::DeployedEvaluator(design::AvrPlantParams{}, o, d), design::InputError);
  d.ts_s = 1e-3;
  o.approx.wh_rad_s = 4000.0;  // beyond pi / Ts
  EXPECT_THROW(realize::DeployedEvaluator(design::AvrPlantParams{}, o, d), design::InputError);
  o.approx.wh_rad_s = 1e3;
  d.delay_samples = -1;
  EXPECT_THROW(realize::DeployedEvaluator(design::AvrPlantParams{}, o, d), design::InputError);
}
