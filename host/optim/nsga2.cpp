#include "host/optim/nsga2.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/hosted/input_error.hpp"
#include "host/optim/batch_evaluate.hpp"
#include "host/optim/canonical_operators.hpp"
#include "host/optim/crowding.hpp"
#include "host/optim/deferred_constraint.hpp"
#include "host/optim/gamultiobj_operators.hpp"
#include "host/optim/survival.hpp"
#include "host/optim/number_text.hpp"

namespace fopid::optim {

void validate(const Nsga2Options& o) {
  const auto fail = [](const char* field, const std::string& what) { throw hosted::InputError(field, what); };
  if (o.population < 4) fail("population", "`population` must be >= 4 (got " + std::to_string(o.population) + ")");
  if (o.generations < 1) fail("generations", "`generations` must be >= 1");
  const auto& c = o.canonical;
  if (!(c.crossover_probability >= 0.0 && c.crossover_probability <= 1.0)) {
    fail("canonical.crossover_probability", "crossover probability must be in [0, 1]");
  }
  if (!(c.eta_c >= 0.0) || !std::isfinite(c.eta_c)) fail("canonical.eta_c", "eta_c must be finite and >= 0");
  if (!(c.eta_m >= 0.0) || !std::isfinite(c.eta_m)) fail("canonical.eta_m", "eta_m must be finite and >= 0");
  if (c.mutation_probability > 1.0 || std::isnan(c.mutation_probability)) {
    fail("canonical.mutation_probability", "mutation probability must be <= 1");
  }
  if (!(o.log_share >= 0.0 && o.log_share <= 1.0)) {
    fail("log_share", "`log_share` must be in [0, 1] (got " + number_text(o.log_share) + ")");
  }
  if (!(o.log_decades > 0.0 && o.log_decades <= 300.0)) {
    fail("log_decades", "`log_decades` must be in (0, 300] (got " + number_text(o.log_decades) + ")");
  }
  const auto& g = o.gamultiobj;
  if (o.operators == OperatorSet::gamultiobj && g.elite_count >= o.population) {
    fail("gamultiobj.elite_count", "`gamultiobj.elite_count` (" + std::to_string(g.elite_count) +
                                       ") must be smaller than `population` (" + std::to_string(o.population) + ")");
  }
  if (!(g.crossover_fraction >= 0.0 && g.crossover_fraction <= 1.0)) {
    fail("gamultiobj.crossover_fraction",
         "`gamultiobj.crossover_fraction` must be in [0, 1] (got " + number_text(g.crossover_fraction) + ")");
  }
  if (!(g.pareto_fraction > 0.0 && g.pareto_fraction <= 1.0)) {
    fail("gamultiobj.pareto_fraction",
         "`gamultiobj.pareto_fraction` must be in (0, 1] (got " + number_text(g.pareto_fraction) + ")");
  }
  if (!(g.mutation_scale >= 0.0) || !std::isfinite(g.mutation_scale)) {
    fail("gamultiobj.mutation_scale", "mutation scale must be finite and >= 0");
  }
  if (!(g.mutation_shrink >= 0.0 && g.mutation_shrink <= 1.0)) {
    fail("gamultiobj.mutation_shrink", "mutation shrink must be in [0, 1]");
  }
}

Nsga2Result run_nsga2(const Problem& problem, const Nsga2Options& options, RandomSource& rng,
                      ThreadPool& pool, const GenerationObserver& observer) {
  validate(options);
  const auto& lo = problem.lower_bounds();
  const auto& hi = problem.upper_bounds();
  validate_bounds(lo, hi);
  if (lo.size() != problem.dimension()) throw std::invalid_argument("bounds do not match dimension");
  for (const std::size_t j : options.log_variables) {
    if (j >= problem.dimension()) {
      throw hosted::InputError("log_variables", "`log_variables` lists variable " + std::to_string(j) + " of a " +
                                                    std::to_string(problem.dimension()) + "-variable problem");
    }
  }

  const std::size_t n = options.population;
  const std::size_t dim = problem.dimension();
  const std::size_t nobj = problem.objective_count();
  const std::size_t n_children =
      options.operators == OperatorSet::gamultiobj ? n - options.gamultiobj.elite_count : n;

  Population parents(n, dim, nobj);
  std::size_t n_corners = 0;
  if (options.corners) {
    n_corners = dim < 20 ? std::min(std::size_t{1} << dim, n / 4) : n / 4;
  }
  const auto n_log = static_cast<std::size_t>(std::lround(options.log_share * static_cast<double>(n - n_corners)));
  std::vector<char> log_drawn(dim, 0);
  for (const std::size_t j : options.log_variables) log_drawn[j] = hi[j] > 0.0 ? 1 : 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto x = parents.x(i);
    if (i < n_corners) {
      for (std::size_t j = 0; j < dim; ++j) x[j] = ((i >> j) & 1U) != 0 ? hi[j] : lo[j];
      continue;
    }
    const bool log_individual = i - n_corners < n_log;
    for (std::size_t j = 0; j < dim; ++j) {
      const double u = rng.uniform();
      if (log_individual && log_drawn[j] != 0) {
        // u counts decades down from the upper bound.
        const double floor = std::max(lo[j], hi[j] * std::pow(10.0, -options.log_decades));
        x[j] = floor > 0.0 ? std::max(floor, hi[j] * std::pow(floor / hi[j], u)) : lo[j] + u * (hi[j] - lo[j]);
      } else {
        x[j] = lo[j] + u * (hi[j] - lo[j]);
      }
    }
  }
  evaluate_batch(problem, parents, 0, n, pool);
  std::size_t evaluations = n;
  // Parents are ranked and drawn by tournament: their deferred constraint must be known.
  std::vector<std::size_t> everyone(n);
  for (std::size_t i = 0; i < n; ++i) everyone[i] = i;
  std::size_t deferred_runs = resolve_deferred(problem, parents, everyone, pool);

  Fronts fronts;
  nondominated_sort(parents, fronts);
  for (const auto& f : fronts) assign_crowding(parents, f);
  if (observer) observer(GenerationInfo{0, evaluations, parents, parents});

  Population children(n_children, dim, nobj);
  Population merged(n + n_children, dim, nobj);
  Population next;
  for (std::size_t gen = 1; gen <= options.generations; ++gen) {
    if (options.operators == OperatorSet::canonical) {
      canonical_offspring(parents, lo, hi, options.canonical, rng, children);
    } else {
      gamultiobj_offspring(parents, lo, hi, options.gamultiobj, gen, options.generations, rng,
                           children);
    }
    evaluate_batch(problem, children, 0, n_children, pool);
    evaluations += n_children;

    for (std::size_t i = 0; i < n; ++i) merged.copy_from(parents, i, i);
    for (std::size_t i = 0; i < n_children; ++i) merged.copy_from(children, i, n + i);
    const auto select = [&](Population& m, Fronts& fr) {
      return options.operators == OperatorSet::canonical
                 ? elitist_selection(m, fr, n)
                 : controlled_elitism_selection(m, fr, n, options.gamultiobj.pareto_fraction);
    };
    copy_selection(merged, select_resolving(problem, merged, fronts, select, pool, deferred_runs), next);
    // The children as the archive sees them: those resolved in survival carry their verdict.
    for (std::size_t i = 0; i < n_children; ++i) children.copy_from(merged, n + i, i);
    std::swap(parents, next);
    if (observer) observer(GenerationInfo{gen, evaluations, parents, children});
  }
  return Nsga2Result{std::move(parents), evaluations, deferred_runs};
}

}  // namespace fopid::optim
