// Exact ZOH discretisation against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "common/hosted/zoh.hpp"

namespace {

TEST(ZohDiscretisation, FirstOrderLagMatchesClosedForm) {
  const double k = 2.5, tau_s = 0.4, h_s = 1e-3;
  Eigen::MatrixXd a(1, 1), b(1, 1);
  a << -1.0 / tau_s;
  b << k / tau_s;
  const auto d = fopid::hosted::zoh_discretise(a, b, h_s);
  EXPECT_NEAR(d.phi(0, 0), std::exp(-h_s / tau_s), 1e-15);
  EXPECT_NEAR(d.gamma(0, 0), k * -std::expm1(-h_s / tau_s), 1e-15);
}

TEST(ZohDiscretisation, DoubleIntegratorMatchesClosedForm) {
  const double h_s = 0.01;
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const auto d = fopid::hosted::zoh_discretise(a, b, h_s);
  EXPECT_NEAR(d.phi(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(d.phi(0, 1), h_s, 1e-15);
  EXPECT_NEAR(d.phi(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(d.gamma(0, 0), h_s * h_s / 2.0, 1e-16);
  EXPECT_NEAR(d.gamma(1, 0), h_s, 1e-15);
}

TEST(ZohDiscretisation, OscillatorMatchesRotation) {
  // x'' = -w^2 x: Phi is the rotation [[cos wh, sin(wh)/w], [-w sin wh, cos wh]].
  const double w = 7.0, h_s = 0.05;
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, -w * w, 0;
  b << 0, 1;
  const auto d = fopid::hosted::zoh_discretise(a, b, h_s);
  EXPECT_NEAR(d.phi(0, 0), std::cos(w * h_s), 1e-14);
  EXPECT_NEAR(d.phi(0, 1), std::sin(w * h_s) / w, 1e-14);
  EXPECT_NEAR(d.phi(1, 0), -w * std::sin(w * h_s), 1e-13);
  EXPECT_NEAR(d.gamma(0, 0), (1.0 - std::cos(w * h_s)) / (w * w), 1e-15);
  EXPECT_NEAR(d.gamma(1, 0), std::sin(w * h_s) / w, 1e-14);
}

}  // namespace
