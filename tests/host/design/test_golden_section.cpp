// Golden-section search: the minimum of a unimodal function to the bracket's resolution, and a
// maximum found as the minimum of the negated function.
#include "host/design/golden_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using fopid::design::golden_section_min;

TEST(GoldenSection, FindsTheMinimumOfAParabola) {
  int calls = 0;
  const auto f = [&calls](double x) {
    ++calls;
    return (x - 1.3) * (x - 1.3) + 2.0;
  };
  const auto r = golden_section_min(f, 0.0, 3.0, 40);
  EXPECT_NEAR(r.x, 1.3, 3.0 * std::pow(0.618034, 40) + 1e-12);
  EXPECT_NEAR(r.value, 2.0, 1e-12);
  EXPECT_EQ(calls, 42) << "two probes, then one evaluation per step";
}

TEST(GoldenSection, TheNegatedFunctionGivesTheMaximum) {
  const auto r = golden_section_min([](double x) { return -std::sin(x); }, 0.0, 3.0, 60);
  EXPECT_NEAR(r.x, std::numbers::pi / 2.0, 1e-6);
  EXPECT_NEAR(-r.value, 1.0, 1e-12);
}

}  // namespace
