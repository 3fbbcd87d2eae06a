#include "host/optim/random_source.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tests/host/optim/scripted_source.hpp"

using fopid::optim::test::Scripted;

TEST(RandomSource, NormalIsBoxMullerOfTwoDraws) {
  // u1 = 0.75 -> 1 - u1 = 0.25, u2 = 0.125: sqrt(-2 ln 0.25) cos(pi / 4) = sqrt(2 ln 4) / sqrt(2)
  Scripted s({0.75, 0.125});
  EXPECT_NEAR(s.normal(), std::sqrt(std::log(4.0)), 1e-15);
}

TEST(RandomSource, NormalMomentsFromUniformSource) {
  // Van der Corput-like equidistributed script would be deterministic; use a long LCG script.
  std::vector<double> v;
  std::uint64_t state = 12345;
  for (int i = 0; i < 400000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    v.push_back(static_cast<double>(state >> 11) * 0x1.0p-53);
  }
  Scripted s(v);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = s.normal();
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(RandomSource, IndexIsFloorAndClamped) {
  Scripted s({0.0, 0.49, 0.5, 0.999999});
  EXPECT_EQ(s.index(2), 0u);
  EXPECT_EQ(s.index(2), 0u);
  EXPECT_EQ(s.index(2), 1u);
  EXPECT_EQ(s.index(2), 1u);
}
