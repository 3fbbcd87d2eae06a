#include "host/optim/nsga2.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/hosted/input_error.hpp"
#include "host/optim/box_problem.hpp"
#include "host/optim/front.hpp"
#include "host/optim/hypervolume.hpp"
#include "host/optim/make_random_source.hpp"
#include "host/optim/zdt.hpp"
#include "tests/host/optim/scripted_source.hpp"

using namespace fopid::optim;

namespace {

// Minimise (x, y) on [0,1]^2 subject to x + y >= 1 (violation 1 - x - y when positive).
// The constrained front is the segment f2 = 1 - f1; HV(1.1, 1.1) = int_0^1 (0.1 + f1) df1 + 0.11 = 0.71.
class Segment final : public BoxProblem {
 public:
  Segment() : BoxProblem({0.0, 0.0}, {1.0, 1.0}, 2) {}
  double evaluate(std::span<const double> x, std::span<double> f) const override {
    f[0] = x[0];
    f[1] = x[1];
    return std::max(0.0, 1.0 - x[0] - x[1]);
  }
};

// Lower bound above the upper one.
class Reversed final : public BoxProblem {
 public:
  Reversed() : BoxProblem({1.0}, {0.0}, 2) {}
  double evaluate(std::span<const double>, std::span<double> f) const override {
    f[0] = f[1] = 0.0;
    return 0.0;
  }
};

// Every point feasible, objectives the two variables: only the initial draws matter.
class Box10 final : public BoxProblem {
 public:
  Box10() : BoxProblem({0.0, 0.0}, {10.0, 10.0}, 2) {}
  double evaluate(std::span<const double> x, std::span<double> f) const override {
    f[0] = x[0];
    f[1] = x[1];
    return 0.0;
  }
};

Nsga2Result run(const Problem& p, Nsga2Options o, const char* rng_name, std::uint64_t seed,
                std::size_t threads) {
  auto rng = make_random_source(rng_name, seed);
  ThreadPool pool(threads);
  return run_nsga2(p, o, *rng, pool);
}

bool same_population(const Population& a, const Population& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < a.dimension(); ++j) {
      if (a.x(i)[j] != b.x(i)[j]) return false;
    }
    if (a.rank(i) != b.rank(i) || a.violation(i) != b.violation(i)) return false;
  }
  return true;
}

}  // namespace

TEST(Nsga2, SameSeedSameResultAtAnyThreadCount) {
  Zdt zdt1(1);
  for (auto ops : {OperatorSet::canonical, OperatorSet::gamultiobj}) {
    Nsga2Options o;
    o.population = 40;
    o.generations = 20;
    o.operators = ops;
    o.gamultiobj.elite_count = 6;
    for (const char* name : {"henon", "logistic", "prng"}) {
      const auto a = run(zdt1, o, name, 3, 1);
      const auto b = run(zdt1, o, name, 3, 2);
      const auto c = run(zdt1, o, name, 3, 3);
      EXPECT_TRUE(same_population(a.population, b.population)) << name;
      EXPECT_TRUE(same_population(a.population, c.population)) << name;
      const auto d = run(zdt1, o, name, 4, 1);
      EXPECT_FALSE(same_population(a.population, d.population)) << name << ": seeds must differ";
    }
  }
}

TEST(Nsga2, ConstrainedFrontIsFeasibleAndCloseToTheSegment) {
  Segment seg;
  Nsga2Options o;
  o.population = 60;
  o.generations = 60;
  const auto r = run(seg, o, "prng", 1, 1);
  const auto front = first_front_points(r.population);
  ASSERT_GT(front.size(), 20u);
  for (std::size_t i = 0; i < r.population.size(); ++i) EXPECT_EQ(r.population.violation(i), 0.0);
  for (const auto& p : front) EXPECT_NEAR(p[0] + p[1], 1.0, 0.05);
  // N points on a segment miss at least the N - 1 triangles between them, about 1 / (2 N).
  EXPECT_GT(hypervolume_2d(front, {1.1, 1.1}), 0.71 - 0.03);
  EXPECT_LE(hypervolume_2d(front, {1.1, 1.1}), 0.71 + 1e-12);
}

TEST(Nsga2, ObserverSeesEveryGenerationAndTheEvaluationBudget) {
  Zdt zdt2(2);
  Nsga2Options o;
  o.population = 20;
  o.generations = 7;
  o.operators = OperatorSet::gamultiobj;
  o.gamultiobj.elite_count = 5;
  auto rng = make_random_source("henon", 0);
  ThreadPool pool(1);
  std::vector<std::size_t> gens, evals;
  const auto r = run_nsga2(zdt2, o, *rng, pool, [&](const GenerationInfo& g) {
    gens.push_back(g.generation);
    evals.push_back(g.evaluations);
  });
  ASSERT_EQ(gens.size(), 8u);
  for (std::size_t g = 0; g < gens.size(); ++g) {
    EXPECT_EQ(gens[g], g);
    EXPECT_EQ(evals[g], 20 + g * 15);  // N initial, then N - E per generation
  }
  EXPECT_EQ(r.evaluations, 20u + 7u * 15u);
}

TEST(Nsga2, GamultiobjFirstFrontRespectsParetoFraction) {
  Zdt zdt1(1);
  Nsga2Options o;
  o.operators = OperatorSet::gamultiobj;
  o.population = 200;
  o.generations = 30;
  const auto r = run(zdt1, o, "henon", 0, 1);
  const auto front = first_front_points(r.population);
  EXPECT_GT(front.size(), 10u);
  EXPECT_LE(front.size(), 70u);  // round(0.35 * 200)
}

TEST(Nsga2, BadOptionsAreRejected) {
  Zdt zdt1(1);
  Nsga2Options o;
  o.population = 3;
  EXPECT_THROW(run(zdt1, o, "prng", 1, 1), std::invalid_argument);
  o.population = 10;
  o.generations = 0;
  EXPECT_THROW(run(zdt1, o, "prng", 1, 1), std::invalid_argument);
  o.generations = 1;
  o.operators = OperatorSet::gamultiobj;
  o.gamultiobj.elite_count = 10;
  EXPECT_THROW(run(zdt1, o, "prng", 1, 1), std::invalid_argument);
  o.gamultiobj.elite_count = 2;
  o.gamultiobj.crossover_fraction = 1.5;
  EXPECT_THROW(run(zdt1, o, "prng", 1, 1), std::invalid_argument);
  o.gamultiobj.crossover_fraction = 0.8;
  EXPECT_NO_THROW(run(zdt1, o, "prng", 1, 1));
  Reversed rev;
  EXPECT_THROW(run(rev, o, "prng", 1, 1), std::invalid_argument);
}

// log_share: the first share of the individuals after the corners draw the listed variables
// log-uniformly over [upper 10^-D, upper]. For D = 3 on [0, 10] that is [0.01, 10], each decade
// holding a third of them, where a uniform draw puts 1 % below 0.1; the other variable and the
// other individuals stay uniform (0.99 above 0.1, 0.9 above 1).
TEST(Nsga2, LogShareDrawsTheListedVariablesLogUniformly) {
  Box10 box;
  Nsga2Options o;
  o.population = 1200;
  o.generations = 1;
  o.corners = true;  // 4 corners first, then 598 log draws, then 598 uniform
  o.log_share = 0.5;
  o.log_variables = {0};
  auto rng = make_random_source("prng", 3);
  ThreadPool pool(2);
  std::vector<std::vector<double>> initial;
  run_nsga2(box, o, *rng, pool, [&](const GenerationInfo& g) {
    if (g.generation != 0) return;
    for (std::size_t i = 0; i < g.evaluated.size(); ++i) initial.push_back({g.evaluated.x(i)[0], g.evaluated.x(i)[1]});
  });
  ASSERT_EQ(initial.size(), 1200u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(initial[i][0] == 0.0 || initial[i][0] == 10.0);
  }
  std::array<int, 3> decade{};  // log draws of x0 in [0.01, 0.1), [0.1, 1), [1, 10]
  int log_x1_below_1 = 0, uniform_x0_below_1 = 0;
  for (std::size_t i = 4; i < 602; ++i) {
    ASSERT_GE(initial[i][0], 0.01);
    ASSERT_LE(initial[i][0], 10.0);
    ++decade[initial[i][0] < 0.1 ? 0 : initial[i][0] < 1.0 ? 1 : 2];
    log_x1_below_1 += initial[i][1] < 1.0 ? 1 : 0;
  }
  for (std::size_t i = 602; i < 1200; ++i) uniform_x0_below_1 += initial[i][0] < 1.0 ? 1 : 0;
  // 598 draws: a third is 199 with a standard deviation of 11.5; a tenth is 60 with 7.3.
  for (const int n : decade) {
    EXPECT_GT(n, 199 - 46);
    EXPECT_LT(n, 199 + 46);
  }
  EXPECT_GT(log_x1_below_1, 60 - 30);
  EXPECT_LT(log_x1_below_1, 60 + 30);
  EXPECT_GT(uniform_x0_below_1, 60 - 30);
  EXPECT_LT(uniform_x0_below_1, 60 + 30);
}

// The convention: the draw u counts decades down from the upper bound, x = upper 10^(-D u), so
// u = 0 gives the upper bound, u = 1/2 half the decades below it and u -> 1 the floor; the
// variables not listed keep lower + u (upper - lower).
TEST(Nsga2, LogDrawCountsDecadesDownFromTheUpperBound) {
  Box10 box;
  Nsga2Options o;
  o.population = 4;
  o.generations = 1;
  o.log_share = 1.0;
  o.log_variables = {0};
  fopid::optim::test::Scripted rng({0.0, 0.25, 0.5, 0.5, 1.0 / 3.0, 0.75, 0.999999, 0.1});
  ThreadPool pool(1);
  std::vector<std::array<double, 2>> initial;
  run_nsga2(box, o, rng, pool, [&](const GenerationInfo& g) {
    if (g.generation != 0) return;
    for (std::size_t i = 0; i < g.evaluated.size(); ++i) initial.push_back({g.evaluated.x(i)[0], g.evaluated.x(i)[1]});
  });
  ASSERT_EQ(initial.size(), 4u);
  EXPECT_DOUBLE_EQ(initial[0][0], 10.0);
  EXPECT_NEAR(initial[1][0], 10.0 * std::pow(10.0, -1.5), 1e-12);
  EXPECT_NEAR(initial[2][0], 1.0, 1e-12);
  EXPECT_NEAR(initial[3][0], 0.01, 1e-6);
  EXPECT_DOUBLE_EQ(initial[0][1], 2.5);
  EXPECT_DOUBLE_EQ(initial[1][1], 5.0);
  EXPECT_DOUBLE_EQ(initial[2][1], 7.5);
  EXPECT_DOUBLE_EQ(initial[3][1], 1.0);
}

TEST(Nsga2, BadLogDrawOptionsNameTheirField) {
  Box10 box;
  const auto field_of = [&](const Nsga2Options& o) {
    try {
      run(box, o, "prng", 1, 1);
    } catch (const fopid::hosted::InputError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  Nsga2Options o;
  o.population = 8;
  o.generations = 1;
  o.log_variables = {1};
  for (const double share : {-0.1, 1.5, std::nan("")}) {
    o.log_share = share;
    EXPECT_EQ(field_of(o), "log_share") << share;
  }
  o.log_share = 1.0;
  for (const double decades : {0.0, -1.0, 301.0, std::nan(""), HUGE_VAL}) {
    o.log_decades = decades;
    EXPECT_EQ(field_of(o), "log_decades") << decades;
  }
  o.log_decades = 300.0;
  EXPECT_EQ(field_of(o), "(accepted)");
  o.log_variables = {2};
  EXPECT_EQ(field_of(o), "log_variables");
}
