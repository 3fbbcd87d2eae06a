#pragma once
// NSGA-II (Deb, Pratap, Agarwal, Meyarivan 2002) with constraint-domination and a choice of
// operator sets.  All random draws happen on the calling thread in a fixed order; only objective
// evaluation is spread over the pool, so a run depends on (problem, options, random source) only.
#include <cstddef>
#include <functional>
#include <vector>

#include "host/optim/nondominated_sort.hpp"
#include "host/optim/operators.hpp"
#include "host/optim/population.hpp"
#include "host/optim/problem.hpp"
#include "host/optim/random_source.hpp"
#include "host/optim/thread_pool.hpp"

namespace fopid::optim {

struct Nsga2Options {
  std::size_t population = 200;
  std::size_t generations = 150;
  OperatorSet operators = OperatorSet::canonical;
  CanonicalParams canonical;
  GamultiobjParams gamultiobj;
  // The first min(2^n, population / 4) individuals of the initial population are corners of the
  // box (corner k takes the upper bound of variable j where bit j of k is set) instead of uniform
  // draws: fronts of box-bounded problems often end on the bounds, and a uniform start reaches
  // them only by chance.
  bool corners = false;
  // A share `log_share` of the other initial individuals draw each variable listed in
  // `log_variables` log-uniformly over [max(lower, upper 10^-log_decades), upper] instead of
  // uniformly over the box (a variable whose upper bound is not positive stays uniform). Gains are
  // scale parameters: a uniform draw over [0, 10] puts 99 % of them above 0.1, so a front that
  // lives at gains of a few hundredths (the ideal FOPID's low-crossover end, kd about 0.05 at
  // mu = 2) is reached only if the generations happen to walk there.
  double log_share = 0.0;
  std::vector<std::size_t> log_variables;
  double log_decades = 3.0;
};

// Throws hosted::InputError naming the field (population, generations, gamultiobj.elite_count,
// gamultiobj.crossover_fraction, ...). The one check of these options: run_nsga2 and every
// configuration that holds them call it.
void validate(const Nsga2Options& options);

struct GenerationInfo {
  std::size_t generation;   // 0 = the evaluated initial population
  std::size_t evaluations;  // cumulative
  const Population& population;  // ranks and crowding are set
  // The individuals evaluated in this generation (generation 0: the initial population), for an
  // external archive; writable so that offer_resolving (deferred_constraint.hpp) can run the
  // deferred constraint of those it would admit.
  Population& evaluated;
};

using GenerationObserver = std::function<void(const GenerationInfo&)>;

struct Nsga2Result {
  Population population;  // final parents, rank 0 = first front
  std::size_t evaluations = 0;
  std::size_t deferred_evaluations = 0;  // runs of the problem's deferred constraint (problem.hpp)
};

// Throws hosted::InputError (an std::invalid_argument) when validate or validate_bounds fails.
Nsga2Result run_nsga2(const Problem& problem, const Nsga2Options& options, RandomSource& rng,
                      ThreadPool& pool, const GenerationObserver& observer = {});

}  // namespace fopid::optim
