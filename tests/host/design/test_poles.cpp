// Closed-loop poles of matrices whose eigenvalues are known in closed form, and of matrices that
// overflowed: those are unstable, never "stable" because a NaN compared false.
#include "host/design/poles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fd = fopid::design;

TEST(Poles, CompanionMatrixOfAKnownPolynomial) {
  // (s + 1)(s + 2)(s + 3) = s^3 + 6 s^2 + 11 s + 6
  Eigen::MatrixXd a(3, 3);
  a << 0, 1, 0, 0, 0, 1, -6, -11, -6;
  const fd::PoleSummary s = fd::poles_of(a);
  EXPECT_TRUE(s.stable);
  EXPECT_EQ(s.rhp_count, 0);
  EXPECT_NEAR(s.slowest.real(), -1.0, 1e-9);
}

TEST(Poles, InfiniteOrNanEntriesAreUnstableAndReturn) {
  for (const double bad : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    Eigen::MatrixXd a(3, 3);
    a << 0, 1, 0, 0, 0, 1, -6, bad, -6;
    const fd::PoleSummary s = fd::poles_of(a);
    EXPECT_FALSE(s.stable);
    EXPECT_EQ(s.rhp_count, 3);
  }
}

// inf >= 2 inf is true: the balancing loop used to divide forever.
TEST(Poles, BalancingLeavesInfiniteRowsAlone) {
  Eigen::MatrixXd a(2, 2);
  a << 0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0;
  fd::balance_in_place(a);
  EXPECT_TRUE(std::isinf(a(0, 1)));
}
