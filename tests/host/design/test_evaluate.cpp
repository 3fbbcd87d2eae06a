// The evaluator against the published values of shared/reference/avr-fopid-design-problem.md.
#include "host/design/evaluate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace fd = fopid::design;

namespace {

struct Row {
  const char* id;
  double j1_rad_s, j2_deg;
  fd::FopidGains g;
};

const Row kFopid[] = {
    {"A1", 5.30366, 114.23, {0.408042, 0.374094, 0.17736, 0.682778, 1.333686}},
    {"B1", 48.91055, 79.09, {0.963224, 0.359946, 0.281638, 0.549116, 1.830795}},
    {"C1", 111.1908, 48.28, {1.037678, 0.365733, 0.654623, 0.549738, 1.871652}},
};
const Row kPid[] = {
    {"A2", 3.40643, 112.82, {0.124406, 0.047737, 0.180737, 1.0, 1.0}},
    {"B2", 8.0412, 72.58, {0.077937, 0.026848, 0.40557, 1.0, 1.0}},
    {"C2", 15.04809, 40.07, {0.015165, 0.148481, 1.018859, 1.0, 1.0}},
};

fd::EvalOptions oustaloup_options(double wb, double wh) {
  fd::EvalOptions o;
  o.approx.method = fd::Approx::oustaloup;
  o.approx.order = 5;
  o.approx.wb_rad_s = wb;
  o.approx.wh_rad_s = wh;
  return o;
}

// Each row with the default (exact) evaluation: crossover within a relative tolerance, phase
// margin within an absolute one, a stable loop, decided by the expected stability test.
template <std::size_t N>
void expect_table_rows(const Row (&rows)[N], double wgc_rel_tol, double pm_tol_deg, const char* stability_method) {
  for (const Row& r : rows) {
    const fd::EvalReport e = fd::evaluate(r.g, fd::AvrPlantParams{}, {});
    EXPECT_NEAR(e.wgc_rad_s, r.j1_rad_s, wgc_rel_tol * r.j1_rad_s) << r.id;
    EXPECT_NEAR(e.pm_deg, r.j2_deg, pm_tol_deg) << r.id;
    EXPECT_TRUE(e.closed_loop_stable) << r.id;
    EXPECT_EQ(e.stability_method, stability_method);
  }
}

}  // namespace

TEST(Table1, PidRowsWithinPointOnePercentAndPointZeroFiveDegree) { expect_table_rows(kPid, 1e-3, 0.05, "eigenvalues"); }

TEST(Table1, FopidRowsExactWithinOnePercentAndOneDegree) {
  expect_table_rows(kFopid, 1e-2, 1.0, "argument-principle");
}

TEST(Table1, B1AndC1WithThePaperOustaloupBand) {
  // reference page: B1 about 42.8 rad/s and 58.7 deg, C1 about 76.7 rad/s and 20.5 deg
  const fd::EvalOptions o = oustaloup_options(1e-2, 1e2);
  const fd::EvalReport b1 = fd::evaluate(kFopid[1].g, fd::AvrPlantParams{}, o);
  EXPECT_NEAR(b1.wgc_rad_s, 42.8, 0.01 * 42.8);
  EXPECT_NEAR(b1.pm_deg, 58.7, 0.01 * 58.7);
  const fd::EvalReport c1 = fd::evaluate(kFopid[2].g, fd::AvrPlantParams{}, o);
  EXPECT_NEAR(c1.wgc_rad_s, 76.7, 0.01 * 76.7);
  EXPECT_NEAR(c1.pm_deg, 20.5, 0.01 * 20.5);
}

TEST(Table1, WideBandOustaloupApproachesTheExactLoop) {
  // reference page: with [1e-3, 1e4] the approximation reproduces the paper's rows; measured
  // here against the exact loop: within 1 degree (C1: 0.71), where [1e-2, 1e2] is 28 degrees off.
  const fd::EvalOptions o = oustaloup_options(1e-3, 1e4);
  for (const Row& r : kFopid) {
    const fd::EvalReport exact = fd::evaluate(r.g, fd::AvrPlantParams{}, {});
    const fd::EvalReport approx = fd::evaluate(r.g, fd::AvrPlantParams{}, o);
    EXPECT_NEAR(approx.pm_deg, exact.pm_deg, 1.0) << r.id;
    EXPECT_NEAR(approx.wgc_rad_s, exact.wgc_rad_s, 0.01 * exact.wgc_rad_s) << r.id;
  }
}

TEST(Table1, ThreeGainCrossoversOfGeffForFopid) {
  // reference page: around 1.9 rad/s, 2.5 rad/s and the main crossover
  const fd::EvalReport e = fd::evaluate(kFopid[1].g, fd::AvrPlantParams{}, {});
  ASSERT_EQ(e.gain_crossovers.size(), 3u);
  EXPECT_NEAR(e.gain_crossovers[0].w_rad_s, 1.9, 0.1);
  EXPECT_NEAR(e.gain_crossovers[1].w_rad_s, 2.5, 0.1);
  EXPECT_LT(e.min_pm_deg, 0.0);  // a negative margin at a lower crossing; the loop is still stable
  EXPECT_TRUE(e.closed_loop_stable);
}

TEST(Stability, AllTable1LoopsStableWithOustaloupAndSlowPolesNearBandEdge) {
  const fd::EvalOptions o = oustaloup_options(1e-2, 1e2);
  for (const Row& r : kFopid) {
    const fd::EvalReport e = fd::evaluate(r.g, fd::AvrPlantParams{}, o);
    EXPECT_TRUE(e.closed_loop_stable) << r.id;
    EXPECT_EQ(e.stability_method, "eigenvalues");
    // reference page: slowest poles near -0.01 to -0.0014 (the lower band edge)
    EXPECT_LT(e.slowest_pole_re, -0.001) << r.id;
    EXPECT_GT(e.slowest_pole_re, -0.02) << r.id;
  }
  for (const Row& r : kPid) EXPECT_TRUE(fd::evaluate(r.g, fd::AvrPlantParams{}, o).closed_loop_stable);
}

TEST(Stability, PublishedPidCases) {
  struct Case {
    fd::FopidGains g;
    double rightmost;
    bool stable;
  };
  for (const Case& c : {Case{{10, 10, 0, 1, 1}, 3.32, false}, Case{{2, 1, 0, 1, 1}, 0.39, false},
                        Case{{1, 0.5, 0.1, 1, 1}, -0.51, true}}) {
    const fd::EvalReport e = fd::evaluate(c.g, fd::AvrPlantParams{}, {});
    EXPECT_EQ(e.closed_loop_stable, c.stable);
    EXPECT_NEAR(e.slowest_pole_re, c.rightmost, 0.005);
  }
}

TEST(Evaluate, StepMetricsOnRequest) {
  fd::EvalOptions o = oustaloup_options(1e-2, 1e2);
  o.step = true;
  const fd::EvalReport e = fd::evaluate(kFopid[1].g, fd::AvrPlantParams{}, o);
  ASSERT_TRUE(e.step.has_value());
  EXPECT_NEAR(e.step->final_value, 1.0, 1e-9);  // split integrator: no steady-state error
  EXPECT_GT(e.step->horizon_s, 500.0);          // slow tail from the pole near the band edge
  o.approx.split_integer = false;
  const fd::EvalReport unsplit = fd::evaluate(kFopid[1].g, fd::AvrPlantParams{}, o);
  ASSERT_TRUE(unsplit.step.has_value());
  EXPECT_GT(std::fabs(unsplit.step->steady_state_error), 1e-3);  // finite-DC-gain "integrator"
}

TEST(Evaluate, ThreadSafeAndDeterministic) {
  const fd::EvalOptions o = oustaloup_options(1e-2, 1e2);
  const fd::EvalReport ref = fd::evaluate(kFopid[2].g, fd::AvrPlantParams{}, o);
  std::vector<double> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] {
      double acc = 0.0;
      for (int i = 0; i < 50; ++i) {
        const fd::EvalReport e = fd::evaluate(kFopid[2].g, fd::AvrPlantParams{}, o);
        acc = e.wgc_rad_s + e.pm_deg + e.slowest_pole_re + e.ms;
      }
      got[t] = acc;
    });
  }
  for (auto& th : threads) th.join();
  for (double g : got) EXPECT_EQ(g, ref.wgc_rad_s + ref.pm_deg + ref.slowest_pole_re + ref.ms);
}

TEST(Stability, ArgumentPrincipleAgreesWithEigenvaluesOnRationalLoops) {
  fd::EvalOptions eig = oustaloup_options(1e-2, 1e2);
  fd::EvalOptions ap = eig;
  ap.stability_method = fd::StabilityMethod::argument_principle;
  int unstable = 0;
  for (const fd::FopidGains& g :
       {kFopid[0].g, kFopid[1].g, kFopid[2].g, kPid[2].g, fd::FopidGains{10, 10, 0, 1, 1},
        fd::FopidGains{2, 1, 0, 1, 1}, fd::FopidGains{10, 10, 0, 0.5, 1},
        fd::FopidGains{4, 6, 0.05, 1.3, 0.4}, fd::FopidGains{3, 0.5, 2.0, 0.8, 1.9}}) {
    const fd::EvalReport a = fd::evaluate(g, fd::AvrPlantParams{}, eig);
    const fd::EvalReport b = fd::evaluate(g, fd::AvrPlantParams{}, ap);
    EXPECT_EQ(a.stability_method, "eigenvalues");
    EXPECT_EQ(b.stability_method, "argument-principle");
    EXPECT_EQ(a.rhp_pole_count, b.rhp_pole_count) << g.kp << "," << g.ki << "," << g.kd;
    unstable += a.closed_loop_stable ? 0 : 1;
  }
  EXPECT_GE(unstable, 3);
}

// Gains so large that the loop response overflows double: the report says why, has NaN margins and
// an unstable verdict (an optimiser's infeasible candidate), and comes back at once.
TEST(Evaluate, OverflowingGainsAreNotEvaluable) {
  fd::EvalOptions o;
  o.stability = true;
  for (const fd::FopidGains& g : {fd::FopidGains{1e200, 0.3, 0.2, 0.5, 1.8}, fd::FopidGains{1e308, 0.3, 0.2, 1.0, 1.0}}) {
    const fd::EvalReport r = fd::evaluate(g, fd::AvrPlantParams{}, o);
    EXPECT_FALSE(r.not_evaluable.empty()) << g.kp;
    EXPECT_FALSE(r.closed_loop_stable) << g.kp;
    EXPECT_TRUE(std::isnan(r.wgc_rad_s) && std::isnan(r.pm_deg)) << g.kp;
  }
  // Paper-size gains stay evaluable.
  EXPECT_TRUE(fd::evaluate(fd::FopidGains{0.408042, 0.374094, 0.17736, 0.682778, 1.333686}, fd::AvrPlantParams{}, o)
                  .not_evaluable.empty());
}
