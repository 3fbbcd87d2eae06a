// Time-domain acceptance: a 60 s closed-loop scenario (set-point step, ramp, input disturbance)
// with the AVR plant discretised exactly (ZOH) and one sample of computation delay, run with the
// float32 and with the Q31 runtime. The error samples each controller received (already in its
// input format: a float, or a Q31 integer) are replayed through the float64 reference (the same
// algorithm with unquantised float64 coefficients and float64 arithmetic); the commands agree
// within 1e-4 of the command full scale. Replaying the same input isolates what the realisation
// adds (coefficient quantisation, arithmetic round-off): the rounding of the input itself belongs
// to the measurement interface, and the derivative's high-frequency gain (Kd wh^mu ~ 3e5 for C1)
// would turn a float32 input rounding of 1e-7 into 3e-2 pu whatever the controller does.
// The float64 reference itself is checked in the linear regime against a direct-form simulation
// of the section polynomials in long double.
#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/model/avr_plant.hpp"
#include "common/runtime/controller.hpp"
#include "host/realize/quantize.hpp"
#include "paper_designs.hpp"

namespace fr = fopid::realize;
namespace rt = fopid::runtime;

namespace {

constexpr double kErrorFs = 2.5;     // pu of voltage error mapped to 2^31 (C1 reaches |e| = 2.2)
constexpr double kCommandFs = 10.0;  // pu of command mapped to 2^31
constexpr double kLimit = 9.99;      // command saturation, pu

struct Plant {
  Eigen::Matrix4d ad;
  Eigen::Vector4d bd;
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  explicit Plant(double ts) {
    const fopid::model::AvrPlantParams p{};
    Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Zero();
    m(0, 0) = -1.0 / p.amplifier.tau_s;
    m(0, 4) = p.amplifier.gain / p.amplifier.tau_s;
    m(1, 0) = p.exciter.gain / p.exciter.tau_s;
    m(1, 1) = -1.0 / p.exciter.tau_s;
    m(2, 1) = p.generator.gain / p.generator.tau_s;
    m(2, 2) = -1.0 / p.generator.tau_s;
    m(3, 2) = p.sensor.gain / p.sensor.tau_s;
    m(3, 3) = -1.0 / p.sensor.tau_s;
    const Eigen::Matrix<double, 5, 5> e = (m * ts).exp();
    ad = e.topLeftCorner<4, 4>();
    bd = e.topRightCorner<4, 1>();
  }
};

double reference_pu(double t) {
  if (t < 1.0) return 0.0;
  if (t < 20.0) return 1.0;
  if (t < 30.0) return 1.0 + 0.005 * (t - 20.0);  // ramp to 1.05
  return 1.05;
}
double disturbance_pu(double t) { return (t >= 40.0 && t < 50.0) ? -0.3 : 0.0; }

// Closed loop: command computed from sample n applied during (n+1, n+2) (one sample of delay).
// Closed loop: command computed from sample n applied during (n+1, n+2) (one sample of delay).
// `quantise` maps the error to what the controller receives (returned as an exact double).
struct ScenarioRun {
  std::vector<double> input, command;
};
template <class Quantise, class Ctl>
ScenarioRun scenario(double ts, Quantise quantise, Ctl step) {
  Plant plant(ts);
  const auto n = static_cast<std::size_t>(60.0 / ts);
  ScenarioRun run;
  run.input.resize(n);
  run.command.resize(n);
  double applied = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * ts;
    run.input[k] = quantise(reference_pu(t) - plant.x(3));
    run.command[k] = step(run.input[k]);
    plant.x = plant.ad * plant.x + plant.bd * (applied + disturbance_pu(t));
    applied = run.command[k];
  }
  return run;
}

double max_deviation_from_reference(const ScenarioRun& run, const rt::Design<rt::Float64>& reference, double* max_abs) {
  rt::Controller<rt::Float64> ref(reference);
  double worst = 0.0;
  for (std::size_t k = 0; k < run.input.size(); ++k) {
    worst = std::max(worst, std::fabs(run.command[k] - ref.step(run.input[k])));
    *max_abs = std::max(*max_abs, std::fabs(run.command[k]));
  }
  return worst;
}

}  // namespace

TEST(TimeDomain, Float32AndQ31StayWithin1e4OfFullScaleOfFloat64) {
  for (const auto& pd : {fr::test::b1(), fr::test::c1()}) {
    for (double ts : {1e-3, 1e-4}) {
      const auto r = fr::test::realise(pd, ts);
      const fr::Limits lim{-kLimit, kLimit};
      const auto q64 = fr::quantize(r.float64, fr::Realization::float64, {}, lim);
      const auto q32 = fr::quantize(r.float64, fr::Realization::float32, {}, lim);
      const auto qq = fr::quantize(r.float64, fr::Realization::q31, {kErrorFs, kCommandFs}, lim);
      const auto d64 = fr::to_runtime_f64(q64);
      const auto d32 = fr::to_runtime_f32(q32);
      const auto dq = fr::to_runtime_q31(qq);
      rt::Controller<rt::Float32> c32(d32);
      rt::Controller<rt::Q31> cq(dq);
      const ScenarioRun r32 = scenario(
          ts, [](double e) { return static_cast<double>(static_cast<float>(e)); },
          [&](double e) { return static_cast<double>(c32.step(static_cast<float>(e))); });
      const ScenarioRun rq = scenario(
          ts, [](double e) { return rt::q31::to_double(rt::q31::from_double(e, kErrorFs), kErrorFs); },
          [&](double e) { return rt::q31::to_double(cq.step(rt::q31::from_double(e, kErrorFs)), kCommandFs); });
      double umax = 0.0;
      const double err32 = max_deviation_from_reference(r32, d64, &umax);
      const double errq = max_deviation_from_reference(rq, d64, &umax);
      double emax = 0.0;
      for (double e : rq.input) emax = std::max(emax, std::fabs(e));
      EXPECT_LT(emax, kErrorFs) << "the Q31 error input must not clip";
      EXPECT_LE(err32 / kCommandFs, 1e-4) << pd.id << " Ts " << ts;
      // Q31 C1 at 0.1 ms is the hard case: the derivative branch's gain (Kd wh^mu Efs/Ufs ~ 7e4 in
      // the Q31 domain) amplifies any rounding between its 12 sections; the runtime carries Q47
      // signals between sections (measured 1.1e-5; rounding each section output to Q31 gave 1.3e-4).
      EXPECT_LE(errq / kCommandFs, 1e-4) << pd.id << " Ts " << ts;
      // The scenario must move the loop: a command that stays near zero would prove nothing.
      EXPECT_GT(umax, 1.0);
      std::printf("[ realise  ] %s Ts=%g: 60 s scenario, max |u - u64| / FS: float32 %.2e, q31 %.2e (max |u| %.2f pu, max |e| %.2f pu)\n",
                  pd.id.c_str(), ts, err32 / kCommandFs, errq / kCommandFs, umax, emax);
    }
  }
}

// The float64 runtime against a long-double direct-form simulation of the section polynomials
// (linear regime: a small smooth input keeps the command far from the limits).
TEST(TimeDomain, Float64RuntimeImplementsTheSectionPolynomials) {
  const auto r = fr::test::realise(fr::test::b1(), 1e-3);
  const auto q = fr::quantize(r.float64, fr::Realization::float64, {}, {-1e6, 1e6});
  const auto eff = fr::effective(q);
  const auto d = fr::to_runtime_f64(q);
  rt::Controller<rt::Float64> ctl(d);
  struct Df1 {
    long double b0, b1, a1, x1 = 0, y1 = 0;
    long double step(long double x) {
      const long double y = b0 * x + b1 * x1 - a1 * y1;
      x1 = x;
      y1 = y;
      return y;
    }
  };
  std::vector<std::vector<Df1>> filt;
  for (const auto& b : eff.branches) {
    std::vector<Df1> f;
    for (const auto& s : b.sections) {
      const auto nd = fr::num_den(s);
      f.push_back({nd.num[0], nd.num[1], nd.den[1]});
    }
    filt.push_back(f);
  }
  double worst = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const double x = 0.01 * std::sin(0.003 * n) + 0.004 * std::sin(0.05 * n);
    long double ref = 0;
    for (std::size_t b = 0; b < filt.size(); ++b) {
      long double v = x;
      for (auto& f : filt[b]) v = f.step(v);
      ref += static_cast<long double>(eff.branches[b].gain) * v;
    }
    worst = std::max(worst, std::fabs(ctl.step(x) - static_cast<double>(ref)));
  }
  EXPECT_LT(worst, 1e-9);
}
