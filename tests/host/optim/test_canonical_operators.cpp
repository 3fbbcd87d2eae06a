#include "host/optim/canonical_operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "host/optim/prng_source.hpp"
#include "tests/host/optim/scripted_source.hpp"

using fopid::optim::test::Scripted;

// Far from the bounds, bounded SBX reduces to Deb's unbounded form beta_q = (2u)^(1/(eta+1)) for
// u <= 1/2.  With eta = 2 and u = 2^-4: 2u = 1/8, beta_q = 1/2, children = mean -+ beta_q (y2-y1)/2.
TEST(Sbx, UnboundedLimitByHand) {
  const std::vector<double> lo{-1e12}, hi{1e12};
  const std::vector<double> p1{1.0}, p2{3.0};
  std::vector<double> c1(1), c2(1);
  Scripted s({0.25 /*take part*/, 0.0625 /*spread*/, 0.9 /*no swap*/});
  fopid::optim::sbx_pair(p1, p2, c1, c2, lo, hi, 2.0, s);
  EXPECT_NEAR(c1[0], 2.0 - 0.5, 1e-9);
  EXPECT_NEAR(c2[0], 2.0 + 0.5, 1e-9);
  // u = 1/2 gives beta_q = 1: the children are the parents.
  Scripted t({0.25, 0.5, 0.9});
  fopid::optim::sbx_pair(p1, p2, c1, c2, lo, hi, 2.0, t);
  EXPECT_NEAR(c1[0], 1.0, 1e-9);
  EXPECT_NEAR(c2[0], 3.0, 1e-9);
}

TEST(Sbx, ChildrenStayInBoundsAndEqualParentsCopy) {
  fopid::optim::PrngSource rng(5);
  const std::vector<double> lo{0.0, -2.0, 5.0}, hi{1.0, 2.0, 5.0};
  for (int k = 0; k < 10000; ++k) {
    std::vector<double> p1{rng.uniform(), 4 * rng.uniform() - 2, 5.0};
    std::vector<double> p2{rng.uniform(), p1[1], 5.0};
    std::vector<double> c1(3), c2(3);
    fopid::optim::sbx_pair(p1, p2, c1, c2, lo, hi, 15.0, rng);
    for (std::size_t j = 0; j < 3; ++j) {
      ASSERT_GE(c1[j], lo[j]);
      ASSERT_LE(c1[j], hi[j]);
      ASSERT_GE(c2[j], lo[j]);
      ASSERT_LE(c2[j], hi[j]);
    }
    EXPECT_EQ(c1[1], p1[1]);  // identical genes are copied
    EXPECT_EQ(c2[1], p2[1]);
  }
}

// Polynomial mutation: u -> 0 lands on the lower bound, u = 1/2 leaves the gene, u -> 1 on the upper.
TEST(PolynomialMutation, EndpointsOfTheDistribution) {
  const std::vector<double> lo{-1.0}, hi{3.0};
  std::vector<double> x{0.5};
  Scripted a({0.0 /*mutate*/, 0.0});
  fopid::optim::polynomial_mutation(x, lo, hi, 20.0, 1.0, a);
  EXPECT_NEAR(x[0], -1.0, 1e-12);
  x = {0.5};
  Scripted b({0.0, 0.5});
  fopid::optim::polynomial_mutation(x, lo, hi, 20.0, 1.0, b);
  EXPECT_NEAR(x[0], 0.5, 1e-12);
  x = {0.5};
  Scripted c({0.0, std::nextafter(1.0, 0.0)});
  fopid::optim::polynomial_mutation(x, lo, hi, 20.0, 1.0, c);
  EXPECT_NEAR(x[0], 3.0, 1e-6);  // u is 2^-53 short of 1
  x = {0.5};
  Scripted d({0.7});  // above probability 0.5: untouched
  fopid::optim::polynomial_mutation(x, lo, hi, 20.0, 0.5, d);
  EXPECT_EQ(x[0], 0.5);
}
