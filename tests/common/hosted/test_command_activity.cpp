// The command's activity against traces whose figures are known by hand.
#include "common/hosted/command_activity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using fopid::hosted::command_activity;

TEST(CommandActivity, ASineInTheTailHasRmsAmplitudeOverRootTwo) {
  // 1000 samples: a ramp for the first 800, then 2 + 0.3 sin(2 pi k / 20) (10 whole periods).
  std::vector<double> u;
  for (int k = 0; k < 800; ++k) u.push_back(k * 0.001);
  for (int k = 0; k < 200; ++k) u.push_back(2.0 + 0.3 * std::sin(2.0 * std::numbers::pi * k / 20.0));
  const auto a = command_activity(u, 1e-3, -5.0, 5.0);
  EXPECT_NEAR(a.rms_about_mean_pu, 0.3 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(a.at_limits_s, 0.0);
}

TEST(CommandActivity, CountsTheTimeAtEitherLimit) {
  // 10 samples at +5, 5 at -5, 85 in between, Ts = 2 ms: 30 ms at the limits.
  std::vector<double> u(100, 1.0);
  for (int k = 0; k < 10; ++k) u[static_cast<std::size_t>(k)] = 5.0;
  for (int k = 10; k < 15; ++k) u[static_cast<std::size_t>(k)] = -5.0;
  const auto a = command_activity(u, 2e-3, -5.0, 5.0);
  EXPECT_DOUBLE_EQ(a.at_limits_s, 0.030);
  EXPECT_EQ(a.rms_about_mean_pu, 0.0);  // the tail is flat
}

TEST(CommandActivity, AnEmptyTraceHasNoFigures) {
  const auto a = command_activity({}, 1e-3, -5.0, 5.0);
  EXPECT_TRUE(std::isnan(a.rms_about_mean_pu));
  EXPECT_TRUE(std::isnan(a.at_limits_s));
}
