// The closed loop's spectrum on matrices whose eigenvalues are known, and on one that overflowed.
#include "host/realize/sampled_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fr = fopid::realize;

TEST(Spectrum, TriangularMatrixHasItsDiagonal) {
  fr::ClosedLoop cl;
  cl.A.resize(3, 3);
  cl.A << 0.5, 7.0, 1.0, 0.0, -0.9, 2.0, 0.0, 0.0, 0.25;
  const fr::Spectrum s = fr::spectrum(cl);
  EXPECT_TRUE(s.trusted);
  EXPECT_EQ(s.unstable, 0);
  EXPECT_NEAR(s.radius, 0.9, 1e-12);
  cl.A(2, 2) = -1.0;  // on the unit circle: not asymptotically stable
  EXPECT_EQ(fr::spectrum(cl).unstable, 1);
}

TEST(Spectrum, NonFiniteMatrixIsUnstableInEveryState) {
  for (const double bad : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    fr::ClosedLoop cl;
    cl.A = Eigen::MatrixXd::Identity(4, 4) * 0.5;
    cl.A(1, 2) = bad;
    const fr::Spectrum s = fr::spectrum(cl);
    EXPECT_FALSE(s.trusted);
    EXPECT_EQ(s.unstable, 4);
    EXPECT_TRUE(std::isinf(s.radius));
    EXPECT_TRUE(std::isinf(fr::spectral_radius(cl)));
  }
}
