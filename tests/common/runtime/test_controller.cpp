// Runtime controller behaviour: golden Q31 vectors from an independent integer model, section
// response against the closed-form impulse response, saturation, anti-windup, reset, bumpless
// start and the NaN guard.
#include "common/runtime/controller.hpp"
#include "tests/common/runtime/design_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace rt = fopid::runtime;

namespace {

struct Golden {
  rt::Design<rt::Q31> design{};
  std::vector<std::int32_t> e, u;
};

Golden load_golden() {
  Golden g;
  std::ifstream in(std::string(FOPID_SOURCE_DIR) + "/tests/common/runtime/golden/q31_golden.txt");
  EXPECT_TRUE(in.good()) << "golden file missing";
  std::string line;
  std::size_t expected = 0;
  rt::Branch<rt::Q31>* br = nullptr;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "limits") {
      ls >> g.design.out_min >> g.design.out_max;
    } else if (tag == "branch") {
      int kind = 0, exp = 0;
      br = &g.design.branches[g.design.n_branches++];
      ls >> kind >> br->gain.q >> exp;
      br->kind = static_cast<rt::BranchKind>(kind);
      br->gain.exp = static_cast<std::int8_t>(exp);
    } else if (tag == "section") {
      int sh = 0, ce = 0;
      auto& s = br->sections[br->n_sections++];
      ls >> s.dp_q >> sh >> s.c_q >> ce;
      s.dp_sh = static_cast<std::int8_t>(sh);
      s.c_exp = static_cast<std::int8_t>(ce);
    } else if (tag == "vectors") {
      ls >> expected;
      break;
    }
  }
  std::int64_t e = 0, u = 0;
  while (in >> e >> u) {
    g.e.push_back(static_cast<std::int32_t>(e));
    g.u.push_back(static_cast<std::int32_t>(u));
  }
  EXPECT_EQ(g.e.size(), expected);
  return g;
}

template <typename T, std::uint32_t Id>
rt::Design<rt::FloatRealization<T, Id>> pi_design(T kp, T k_int, T lo, T hi) {
  return rt::test::DesignBuilder<rt::FloatRealization<T, Id>>(lo, hi).p(kp).i(k_int).design;
}

}  // namespace

TEST(ControllerQ31, GoldenVectorsBitExact) {
  const Golden g = load_golden();
  ASSERT_GT(g.e.size(), 1000u);
  rt::Controller<rt::Q31> ctl(g.design);
  std::size_t saturated_steps = 0;
  for (std::size_t k = 0; k < g.e.size(); ++k) {
    ASSERT_EQ(ctl.step(g.e[k]), g.u[k]) << "first mismatch at sample " << k;
    saturated_steps += ctl.saturated() ? 1u : 0u;
  }
  EXPECT_GT(saturated_steps, 100u) << "the vectors must exercise saturation and anti-windup";
}

// One section H = (1 - q z^-1)/(1 - p z^-1): impulse response h[0] = 1, h[n] = (p - q) p^(n-1)
// = c dp p^(n-1). Slow pole (dp = 2e-5), as at the lower Oustaloup band edge at 1 ms.
TEST(ControllerSection, ImpulseResponseMatchesClosedForm) {
  const double dp = 2e-5, c = -0.37;
  const auto d64 = rt::test::DesignBuilder<rt::Float64>(-10.0, 10.0).p(1.0, {{dp, c}}).design;
  const auto d32 =
      rt::test::DesignBuilder<rt::Float32>(-10.0f, 10.0f).p(1.0f, {{static_cast<float>(dp), static_cast<float>(c)}}).design;
  rt::Design<rt::Q31> dq{};
  dq.n_branches = 1;
  dq.out_min = INT32_MIN;
  dq.out_max = INT32_MAX;
  // dp = 2e-5 = dp_q 2^-(31 + 15); c = -0.37 = c_q 2^-31.
  const auto dp_q = static_cast<std::int32_t>(std::lround(dp * std::ldexp(1.0, 46)));
  const auto c_q = static_cast<std::int32_t>(std::lround(c * std::ldexp(1.0, 31)));
  dq.branches[0] = {rt::BranchKind::proportional, {INT32_MAX, 0}, 1, {{dp_q, 15, c_q, 0}}};
  const double dp_qd = dp_q * std::ldexp(1.0, -46), c_qd = c_q * std::ldexp(1.0, -31);

  rt::Controller<rt::Float64> c64(d64);
  rt::Controller<rt::Float32> c32(d32);
  rt::Controller<rt::Q31> cq(dq);
  const double amp = 0.5;
  for (int n = 0; n < 200000; ++n) {
    const double x = n == 0 ? amp : 0.0;
    const double h = n == 0 ? 1.0 : c * dp * std::pow(1.0 - dp, n - 1);
    const double hq = n == 0 ? 1.0 : c_qd * dp_qd * std::pow(1.0 - dp_qd, n - 1);
    const double y64 = c64.step(x);
    const double y32 = static_cast<double>(c32.step(static_cast<float>(x)));
    const double yq = rt::q31::to_double(cq.step(rt::q31::from_double(x, 1.0)), 1.0) *
                      (std::ldexp(1.0, 31) / INT32_MAX);  // undo the gain 1 - 2^-31 of the table
    ASSERT_NEAR(y64, amp * h, 1e-15) << n;
    // float32: relative coefficient error ~6e-8 on dp and c, plus state round-off.
    ASSERT_NEAR(y32, amp * h, 1e-7 + 1e-6 * std::abs(amp * h)) << n;
    // Q31: the state carries 62 fractional bits; one output LSB is 4.7e-10.
    ASSERT_NEAR(yq, amp * hq, 3e-9) << n;
  }
}

TEST(ControllerFloat, SaturationAndAntiWindup) {
  const float k_int = 1e-3f;
  auto d = pi_design<float, 1>(1.0f, k_int, -2.0f, 2.0f);
  rt::Controller<rt::Float32> ctl(d);
  float u = 0.0f;
  for (int n = 0; n < 5000; ++n) {
    u = ctl.step(1.0f);
    ASSERT_LE(u, 2.0f);
  }
  EXPECT_EQ(u, 2.0f);
  EXPECT_TRUE(ctl.saturated());
  // Without anti-windup the integrator would hold 5000 * 2e-3 = 10. With it, it stopped at
  // out_max - P = 1 (within one increment), so the command leaves saturation at once.
  u = ctl.step(-0.1f);
  EXPECT_NEAR(u, -0.1f + 1.0f, 2.0f * 2.0f * k_int);
  EXPECT_FALSE(ctl.saturated());
}

TEST(ControllerQ31, SaturationAndAntiWindup) {
  rt::Design<rt::Q31> d{};
  d.n_branches = 2;
  d.out_min = -(1 << 30);
  d.out_max = 1 << 30;                                          // +-0.5 FS
  d.branches[0] = {rt::BranchKind::proportional, {1 << 30, 1}, 0, {}};  // gain 1
  d.branches[1] = {rt::BranchKind::integral, {1 << 30, -10}, 0, {}};    // 2^-11 per (x + x_prev)
  rt::Controller<rt::Q31> ctl(d);
  const std::int32_t quarter = 1 << 29;
  for (int n = 0; n < 20000; ++n) ASSERT_LE(ctl.step(quarter), d.out_max);
  EXPECT_EQ(ctl.last_command(), d.out_max);
  // Integrator stopped at 0.5 - 0.25 = 0.25 FS (+ at most one increment of 2^-11 * 0.5 FS).
  const std::int32_t u = ctl.step(-quarter);
  const std::int64_t expect = 0;  // -0.25 + 0.25
  EXPECT_LE(std::llabs(u - expect), (std::int64_t{1} << 31) >> 11);
  EXPECT_FALSE(ctl.saturated());
}

TEST(ControllerFloat, ResetRestoresInitialBehaviour) {
  auto d = pi_design<double, 3>(0.7, 1e-2, -5.0, 5.0);
  d.branches[1].n_sections = 1;
  d.branches[1].sections[0] = {1e-3, -0.5};
  rt::Controller<rt::Float64> a(d), b(d);
  for (int n = 0; n < 1000; ++n) a.step(std::sin(0.01 * n));
  a.reset();
  EXPECT_EQ(a.step(0.0), 0.0);
  a.reset();
  for (int n = 0; n < 100; ++n) EXPECT_EQ(a.step(0.3), b.step(0.3));
}

TEST(ControllerFloat, BumplessStartAndDesignSwitch) {
  auto d1 = pi_design<float, 1>(0.8f, 5e-4f, -3.0f, 3.0f);
  d1.branches[1].n_sections = 2;
  d1.branches[1].sections[0] = {1e-4f, -0.4f};
  d1.branches[1].sections[1] = {1e-2f, -0.3f};
  rt::Controller<rt::Float32> ctl(d1);
  ctl.start(1.25f, 0.1f);
  const float u0 = ctl.step(0.1f);
  EXPECT_NEAR(u0, 1.25f, 1e-6f);
  float prev = u0;
  for (int n = 0; n < 100; ++n) {  // steady error: command changes only by integration, smoothly
    const float u = ctl.step(0.1f);
    EXPECT_LT(std::abs(u - prev), 1e-3f);
    prev = u;
  }
  auto d2 = pi_design<float, 1>(2.0f, 1e-3f, -3.0f, 3.0f);
  const float before = ctl.last_command();
  ctl.select(d2, 0.1f);
  EXPECT_NEAR(ctl.step(0.1f), before, 1e-6f);
}

TEST(ControllerQ31, BumplessStart) {
  const Golden g = load_golden();
  rt::Controller<rt::Q31> ctl(g.design);
  const std::int32_t u0 = 1 << 29, e0 = 1 << 24;
  ctl.start(u0, e0);
  // Only the rounding of the integrator seeding remains: a few LSB of 2^-31.
  EXPECT_LE(std::llabs(static_cast<std::int64_t>(ctl.step(e0)) - u0), 4);
}

TEST(ControllerFloat, NanAndInfAreReportedNotPropagated) {
  auto d = pi_design<float, 1>(1.0f, 1e-3f, -2.0f, 2.0f);
  d.branches[1].n_sections = 1;
  d.branches[1].sections[0] = {1e-3f, -0.5f};
  rt::Controller<rt::Float32> ctl(d), twin(d);
  for (int n = 0; n < 50; ++n) {
    ctl.step(0.2f);
    twin.step(0.2f);
  }
  const float last = ctl.last_command();
  EXPECT_EQ(ctl.step(std::numeric_limits<float>::quiet_NaN()), last);
  EXPECT_EQ(ctl.step(std::numeric_limits<float>::infinity()), last);
  EXPECT_TRUE(ctl.faulted());
  EXPECT_EQ(ctl.fault_count(), 2u);
  // States were not touched: the controller continues exactly like its twin that never saw a NaN.
  for (int n = 0; n < 50; ++n) EXPECT_EQ(ctl.step(0.2f), twin.step(0.2f));
  ctl.clear_fault();
  EXPECT_FALSE(ctl.faulted());
}
