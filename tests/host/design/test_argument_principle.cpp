// The argument-principle stability test against Routh-Hurwitz (rational loops) and against the
// eigenvalues of a wide-band, high-order Oustaloup model (fractional loops), stable and unstable.
#include "host/design/argument_principle.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "host/design/closed_loop.hpp"
#include "host/design/controller.hpp"
#include "host/design/plant.hpp"
#include "host/design/poles.hpp"

namespace fd = fopid::design;
using cd = std::complex<double>;

TEST(ArgumentPrinciple, ThirdOrderLagAgainstRouth) {
  // 1 + K / (s + 1)^3 = 0: stable for K < 8, two right-half-plane roots for K > 8
  for (double k : {2.0, 7.5, 8.5, 30.0}) {
    const auto at_s = [k](cd s) { return k / ((s + 1.0) * (s + 1.0) * (s + 1.0)); };
    const auto jw = [&](double w) { return at_s({0.0, w}); };
    const fd::WindingResult r = fd::rhp_zeros_of_one_plus(at_s, jw);
    EXPECT_TRUE(r.resolved);
    EXPECT_EQ(r.rhp_zero_count, k > 8.0 ? 2 : 0) << k;
  }
}

TEST(ArgumentPrinciple, PidAvrLoopsAgainstEigenvalues) {
  const fd::AvrPlantParams plant;
  for (const fd::FopidGains& g : {fd::FopidGains{10, 10, 0, 1, 1}, fd::FopidGains{2, 1, 0, 1, 1},
                                  fd::FopidGains{1, 0.5, 0.1, 1, 1}}) {
    const fd::ControllerModel c = fd::build_controller(g, {});
    const auto at_s = [&](cd s) {
      const auto p = fd::plant_at(plant, s);
      return c.at(s) * p.forward * p.sensor;
    };
    const auto jw = [&](double w) { return at_s({0.0, w}); };
    const fd::WindingResult r = fd::rhp_zeros_of_one_plus(at_s, jw);
    const fd::PoleSummary ps = fd::poles_of(fd::closed_loop_model(c, plant).a);
    EXPECT_EQ(r.rhp_zero_count, ps.rhp_count) << g.kp << "," << g.ki << "," << g.kd;
  }
}

TEST(ArgumentPrinciple, ExactFractionalLoopsAgainstWideBandOustaloup) {
  // Independent check: N = 12 Oustaloup on [1e-4, 1e4] (25 pairs per operator) approximates
  // s^alpha to a fraction of a degree over the decades where these loops cross. (Wider bands
  // make the cascade so non-normal that eigenvalues near wb lose accuracy.)
  const fd::AvrPlantParams plant;
  fd::ApproxOptions wide;
  wide.method = fd::Approx::oustaloup;
  wide.order = 12;
  wide.wb_rad_s = 1e-4;
  wide.wh_rad_s = 1e4;
  int unstable_seen = 0, stable_seen = 0;
  for (const fd::FopidGains& g :
       {fd::FopidGains{0.963224, 0.359946, 0.281638, 0.549116, 1.830795},
        fd::FopidGains{0.408042, 0.374094, 0.17736, 0.682778, 1.333686},
        fd::FopidGains{10, 10, 0, 0.5, 1}, fd::FopidGains{4, 6, 0.05, 1.3, 0.4},
        fd::FopidGains{2, 1, 0, 0.9, 1}, fd::FopidGains{1, 3, 0, 1.7, 1},
        fd::FopidGains{0.5, 0.2, 0.3, 0.4, 1.5}}) {
    const fd::ControllerModel exact = fd::build_controller(g, {});
    const auto at_s = [&](cd s) {
      const auto p = fd::plant_at(plant, s);
      return exact.at(s) * p.forward * p.sensor;
    };
    const auto jw = [&](double w) {
      const auto p = fd::plant_response(plant, w);
      return exact.response(w) * p.forward * p.sensor;
    };
    const fd::WindingResult r = fd::rhp_zeros_of_one_plus(at_s, jw);
    const fd::ControllerModel approx = fd::build_controller(g, wide);
    const fd::PoleSummary ps = fd::poles_of(fd::closed_loop_model(approx, plant).a);
    EXPECT_TRUE(r.resolved);
    EXPECT_EQ(r.rhp_zero_count, ps.rhp_count) << g.kp << "," << g.ki << "," << g.kd << ","
                                               << g.lambda << "," << g.mu;
    (ps.rhp_count > 0 ? unstable_seen : stable_seen)++;
  }
  // the set must exercise both outcomes, or the comparison proves nothing
  EXPECT_GE(unstable_seen, 2);
  EXPECT_GE(stable_seen, 2);
}

// A loop that is NaN on part of the path has no winding number: reported as not finite at once,
// never bisected to 2^40 evaluations (which is what hung `evaluate --gains 1e200,...`).
TEST(ArgumentPrinciple, NonFiniteLoopStopsAndSaysSo) {
  long calls = 0;
  const auto at_s = [&calls](cd s) {
    ++calls;
    return s.imag() > 5.0 ? cd(std::numeric_limits<double>::quiet_NaN(), 0.0) : 1.0 / (s + 1.0);
  };
  const auto jw = [&](double w) { return at_s({0.0, w}); };
  const fd::WindingResult r = fd::rhp_zeros_of_one_plus(at_s, jw);
  EXPECT_FALSE(r.finite);
  EXPECT_FALSE(r.resolved);
  EXPECT_LT(calls, 100000);
}
