#include <gtest/gtest.h>

#include <utility>

#include "hil/plant/signal_profile.hpp"

namespace {

using fopid::hil::SignalProfile;

TEST(SignalProfile, StepsHoldEachValue) {
  SignalProfile p(SignalProfile::Kind::steps, 0.0, {{0.5, 1.0}, {2.0, 0.8}});
  // (time, value): each step's value holds from its time to the next step, the first from t = 0.
  for (const auto& [t_s, value] : {std::pair{0.0, 0.0}, {0.4999, 0.0}, {0.5, 1.0}, {1.9, 1.0}, {2.0, 0.8}, {100.0, 0.8}}) {
    EXPECT_EQ(p.at(t_s), value) << t_s;
  }
  EXPECT_EQ(p.first_change_s(), 0.5);
  EXPECT_TRUE(p.validate().empty());
}

TEST(SignalProfile, LinearRamps) {
  SignalProfile p(SignalProfile::Kind::linear, 0.0, {{1.0, 1.0}, {3.0, 0.0}});
  EXPECT_DOUBLE_EQ(p.at(0.5), 0.5);
  EXPECT_DOUBLE_EQ(p.at(1.0), 1.0);
  EXPECT_DOUBLE_EQ(p.at(2.0), 0.5);
  EXPECT_DOUBLE_EQ(p.at(5.0), 0.0);
}

TEST(SignalProfile, RejectsDecreasingOrNegativeTimes) {
  EXPECT_FALSE(SignalProfile(SignalProfile::Kind::steps, 0.0, {{1.0, 1.0}, {0.5, 0.0}}).validate().empty());
  EXPECT_FALSE(SignalProfile(SignalProfile::Kind::steps, 0.0, {{-1.0, 1.0}}).validate().empty());
  EXPECT_EQ(SignalProfile(SignalProfile::Kind::steps, 1.0, {{1.0, 1.0}}).first_change_s(), -1.0);
}

}  // namespace
