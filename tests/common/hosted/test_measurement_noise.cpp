#include <gtest/gtest.h>

#include <cmath>

#include "common/hosted/measurement_noise.hpp"

namespace {

using fopid::hosted::MeasurementNoise;

TEST(MeasurementNoise, HasTheRequestedMomentsWithinSamplingError) {
  MeasurementNoise n(0.01, 42);
  const int count = 200000;
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  for (int i = 0; i < count; ++i) {
    const double x = n.next_pu() / 0.01;
    sum += x;
    sum_sq += x * x;
    sum_4 += x * x * x * x;
  }
  const double mean = sum / count;
  const double var = sum_sq / count - mean * mean;
  // Standard errors for N(0,1): mean 1/sqrt(n), variance sqrt(2/n), fourth moment sqrt(96/n); 5 sigma.
  EXPECT_LT(std::abs(mean), 5.0 / std::sqrt(count));
  EXPECT_LT(std::abs(var - 1.0), 5.0 * std::sqrt(2.0 / count));
  EXPECT_LT(std::abs(sum_4 / count - 3.0), 5.0 * std::sqrt(96.0 / count));
}

TEST(MeasurementNoise, SameSeedSameSequenceOtherSeedOtherSequence) {
  MeasurementNoise a(1.0, 7), b(1.0, 7), c(1.0, 8);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const double va = a.next_pu();
    EXPECT_EQ(va, b.next_pu());
    if (va != c.next_pu()) ++differ;
  }
  EXPECT_EQ(differ, 100);
}

TEST(MeasurementNoise, ZeroStdIsSilent) {
  MeasurementNoise n(0.0, 1);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(n.next_pu(), 0.0);
}

}  // namespace
