// The split of a design for derivative on the measurement: the two parts add up to the whole law
// while nothing saturates, the derivative part never saturates, and a design without a
// derivative yields a part that is zero. Expected values from the difference equations of
// common/runtime/table.hpp worked by hand.
#include "common/runtime/derivative_split.hpp"

#include <gtest/gtest.h>

#include "common/runtime/controller.hpp"
#include "tests/common/runtime/design_builder.hpp"

namespace {

namespace rt = fopid::runtime;

// P 0.5, trapezoidal integrator increment gain 0.01, derivative 0.2 with the roll-off section
// dp = 0.5, c = -1 (zero at z = 1): limits +-5.
rt::Design<rt::Float32> pid() {
  return rt::test::DesignBuilder<rt::Float32>(-5.0f, 5.0f).p(0.5f).i(0.01f).d(0.2f, {{0.5f, -1.0f}}).design;
}

TEST(DerivativeSplit, DerivativeOnlyKeepsJustTheDerivativeBranch) {
  const auto d = rt::derivative_only(pid());
  ASSERT_EQ(d.n_branches, 1u);
  EXPECT_EQ(d.branches[0].kind, rt::BranchKind::derivative);
  rt::Controller<rt::Float32> c(d);
  // y = x + c v, v += dp (x - v): from rest with x = 1, kd (1 - dp)^n
  EXPECT_NEAR(c.step(1.0f), 0.2f, 1e-6f);
  EXPECT_NEAR(c.step(1.0f), 0.1f, 1e-6f);
  rt::Design<rt::Float32> no_d = pid();
  no_d.n_branches = 2;
  const auto zero = rt::derivative_only(no_d);  // a controller refers to its design: keep it alive
  rt::Controller<rt::Float32> z(zero);
  EXPECT_EQ(z.step(1.0f), 0.0f);
}

TEST(DerivativeSplit, DerivativeOnlyNeverSaturates) {
  rt::Design<rt::Float32> big = pid();
  big.branches[2].gain = 100.0f;  // 100 pu on a unit step: far beyond the design's 5 pu
  const auto d = rt::derivative_only(big);
  rt::Controller<rt::Float32> c(d);
  EXPECT_NEAR(c.step(1.0f), 100.0f, 1e-4f);
}

TEST(DerivativeSplit, WithoutDerivativeKeepsPAndIAndTheLimits) {
  const rt::Design<rt::Float32> whole_design = pid();
  const auto pi = rt::without_derivative(whole_design);
  ASSERT_EQ(pi.n_branches, 2u);
  for (std::size_t b = 0; b < pi.n_branches; ++b) EXPECT_NE(pi.branches[b].kind, rt::BranchKind::derivative);
  EXPECT_EQ(pi.out_min, whole_design.out_min);
  EXPECT_EQ(pi.out_max, whole_design.out_max);
  const auto d = rt::derivative_only(whole_design);
  rt::Controller<rt::Float32> whole(whole_design), a(pi), b(d);
  for (int n = 0; n < 5; ++n) {
    const float e = 0.3f * static_cast<float>(n % 3) - 0.1f;
    EXPECT_NEAR(whole.step(e), a.step(e) + b.step(e), 1e-6f) << n;
  }
}

TEST(DerivativeSplit, Q31PartsHaveUnboundedLimitsAndAZeroGainFallback) {
  rt::Design<rt::Q31> d{};
  d.n_branches = 2;
  d.out_min = -1000;
  d.out_max = 1000;
  d.branches[0].kind = rt::BranchKind::proportional;
  d.branches[0].gain = {1 << 30, 0};
  d.branches[1].kind = rt::BranchKind::derivative;
  d.branches[1].gain = {1 << 29, 0};
  const auto only = rt::derivative_only(d);
  EXPECT_EQ(only.out_min, INT32_MIN);
  EXPECT_EQ(only.out_max, INT32_MAX);
  EXPECT_EQ(only.branches[0].kind, rt::BranchKind::derivative);
  EXPECT_EQ(only.branches[0].gain.q, 1 << 29);
  const auto pi = rt::without_derivative(d);
  ASSERT_EQ(pi.n_branches, 1u);
  EXPECT_EQ(pi.out_min, -1000);
  EXPECT_EQ(pi.branches[1].gain.q, 0) << "the removed slot is cleared";
  d.n_branches = 1;
  const auto none = rt::derivative_only(d);
  EXPECT_EQ(none.branches[0].kind, rt::BranchKind::proportional);
  EXPECT_EQ(none.branches[0].gain.q, 0);
  EXPECT_EQ(none.branches[0].gain.exp, 0);
}

static_assert(rt::derivative_only(rt::Design<rt::Float32>{}).n_branches == 1, "usable in constant expressions");

}  // namespace
