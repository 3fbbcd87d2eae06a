#include "host/optim/front_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/hosted/input_error.hpp"
#include "host/optim/batch_evaluate.hpp"
#include "host/optim/deferred_constraint.hpp"

namespace fopid::optim {

void validate(const FrontRefinementOptions& o) {
  if (o.rounds > 0 && o.children_per_round < 1) {
    throw hosted::InputError("refinement.children_per_round", "refinement needs at least one child per round");
  }
  if (!(o.sigma_start > 0.0) || !std::isfinite(o.sigma_start)) {
    throw hosted::InputError("refinement.sigma_start", "refinement sigma_start must be finite and > 0");
  }
  if (!(o.ends_share >= 0.0 && o.ends_share <= 1.0)) {
    throw hosted::InputError("refinement.ends_share", "refinement ends_share must be in [0, 1]");
  }
  if (!(o.relative_share >= 0.0 && o.relative_share <= 1.0)) {
    throw hosted::InputError("refinement.relative_share", "refinement relative_share must be in [0, 1]");
  }
  if (!(o.gap_share >= 0.0 && o.gap_share <= 1.0)) {
    throw hosted::InputError("refinement.gap_share", "refinement gap_share must be in [0, 1]");
  }
  if (!(o.repair_share >= 0.0 && o.repair_share < 1.0)) {
    throw hosted::InputError("refinement.repair_share", "refinement repair_share must be in [0, 1)");
  }
  if (!(o.bisect_share >= 0.0 && o.repair_share + o.bisect_share < 1.0)) {
    throw hosted::InputError("refinement.bisect_share",
                             "refinement bisect_share must be >= 0 and below 1 - repair_share (a round needs a child)");
  }
  if (o.bisect_steps < 1 || o.bisect_steps > 52) {
    throw hosted::InputError("refinement.bisect_steps", "refinement bisect_steps must be in 1 .. 52");
  }
  if (o.repair_edge_steps > 52) {
    throw hosted::InputError("refinement.repair_edge_steps", "refinement repair_edge_steps must be in 0 .. 52");
  }
  if (!(o.extension_share >= 0.0 && o.extension_share <= 1.0)) {
    throw hosted::InputError("refinement.extension_share", "refinement extension_share must be in [0, 1]");
  }
  if (!(o.sigma_end > 0.0) || !(o.sigma_end <= o.sigma_start)) {
    throw hosted::InputError("refinement.sigma_end", "refinement sigma_end must be in (0, sigma_start]");
  }
}

namespace {

// For each end, up to `count` other members in ascending distance from it in objective space
// normalised by the front's range per objective (ties by index).
std::vector<std::vector<std::size_t>> nearest_members(const Population& front, const std::vector<std::size_t>& ends,
                                                      std::size_t count) {
  const std::size_t nobj = front.objective_count();
  std::vector<double> lo(nobj, 0.0), span(nobj, 0.0);
  for (std::size_t m = 0; m < nobj; ++m) {
    double a = front.f(0)[m], b = a;
    for (std::size_t i = 1; i < front.size(); ++i) {
      a = std::min(a, front.f(i)[m]);
      b = std::max(b, front.f(i)[m]);
    }
    lo[m] = a;
    span[m] = b > a ? b - a : 1.0;
  }
  std::vector<std::vector<std::size_t>> out;
  for (const std::size_t e : ends) {
    std::vector<std::pair<double, std::size_t>> d;
    for (std::size_t i = 0; i < front.size(); ++i) {
      if (i == e) continue;
      double s = 0.0;
      for (std::size_t m = 0; m < nobj; ++m) {
        const double u = (front.f(i)[m] - front.f(e)[m]) / span[m];
        s += u * u;
      }
      d.emplace_back(s, i);
    }
    std::sort(d.begin(), d.end());
    std::vector<std::size_t> pick;
    for (std::size_t k = 0; k < std::min(count, d.size()); ++k) pick.push_back(d[k].second);
    out.push_back(std::move(pick));
  }
  return out;
}

// Along a two-objective front sorted by f1: the members in that order and the cumulative areas of
// the rectangles between neighbours (empty for other objective counts or fewer than two members).
struct Gaps {
  std::vector<std::size_t> order;
  std::vector<double> cumulative_area;
};

Gaps front_gaps(const Population& front) {
  Gaps g;
  if (front.objective_count() != 2 || front.size() < 2) return g;
  g.order.resize(front.size());
  for (std::size_t i = 0; i < front.size(); ++i) g.order[i] = i;
  std::sort(g.order.begin(), g.order.end(), [&](std::size_t a, std::size_t b) {
    return front.f(a)[0] != front.f(b)[0] ? front.f(a)[0] < front.f(b)[0] : a < b;
  });
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < g.order.size(); ++k) {
    const auto a = front.f(g.order[k]), b = front.f(g.order[k + 1]);
    total += std::fabs(b[0] - a[0]) * std::fabs(b[1] - a[1]);
    g.cumulative_area.push_back(total);
  }
  if (!(total > 0.0) || !std::isfinite(total)) return Gaps{};
  return g;
}

// Line searches from the children an additive one-variable step (step_fraction > 0) made
// infeasible, along one other variable each (drawn at random). The feasible set passes through
// the parent, so the search starts with the child's own step, as a fraction of the range, in a
// random direction; a step is accepted when it lowers the violation and is then doubled; a
// failure reverses it (the first time at the same size, then halved); at most kRepairSteps
// steps. A search that ends on a feasible point the
// archive admits continues along the sheet it found: the next point is predicted along the secant
// from the previous point on the sheet (the parent first) and, when infeasible, corrected by a
// new line search along the same variable, at most kContinuations times. All searches together
// one batch at a time, until `budget` evaluations are spent. Every point is offered to the
// archive. Returns the evaluations spent.
std::size_t repair_children(const Problem& problem, ParetoArchive& archive, const Population& children,
                            const std::vector<std::size_t>& moved, const std::vector<double>& moved_from,
                            const std::vector<double>& step_fraction, std::size_t edge_steps,
                            std::size_t budget, RandomSource& rng, ThreadPool& pool) {
  constexpr std::size_t kRepairSteps = 6;
  constexpr std::size_t kContinuations = 8;
  const auto& lo = problem.lower_bounds();
  const auto& hi = problem.upper_bounds();
  const std::size_t dim = problem.dimension();
  struct Search {
    std::vector<double> x;  // the last infeasible point, or the predicted one
    double violation = 0.0;
    std::size_t variable = 0;
    double step = 0.0;
    double first_step = 0.0;
    bool turned = false;
    std::vector<double> on_sheet;  // the last feasible point: the parent, then each admitted end
    bool predicted = false;        // x is a prediction, to be evaluated as it is
    std::size_t continuations = 0;
    std::size_t steps_left = kRepairSteps;
    std::size_t edge_left = 0;       // > 0 while bisecting between x (infeasible) and `feasible`
    std::vector<double> feasible;    // the bisection's feasible end
    bool feasible_admitted = false;  // whether the archive admitted it as its batch arrived
  };
  std::vector<Search> active;
  for (std::size_t i = 0; i < children.size() && active.size() < budget && dim > 1; ++i) {
    const double v = children.violation(i);
    if (moved[i] >= dim || !(step_fraction[i] > 0.0) || !(v > 0.0) || !std::isfinite(v)) continue;
    const std::size_t k = (moved[i] + 1 + rng.index(dim - 1)) % dim;
    const double h = step_fraction[i] * (hi[k] - lo[k]) * (rng.uniform() < 0.5 ? -1.0 : 1.0);
    const auto x = children.x(i);
    Search sr;
    sr.x.assign(x.begin(), x.end());
    sr.violation = v;
    sr.variable = k;
    sr.step = sr.first_step = h;
    sr.on_sheet = sr.x;
    sr.on_sheet[moved[i]] = moved_from[i];
    active.push_back(std::move(sr));
  }
  std::size_t spent = 0;
  Population probes;
  for (std::size_t probe = 0;
       probe < (kRepairSteps + 1 + edge_steps) * (kContinuations + 1) && !active.empty() && spent < budget;
       ++probe) {
    if (active.size() > budget - spent) active.resize(budget - spent);
    probes.reset(active.size(), dim, problem.objective_count());
    for (std::size_t a = 0; a < active.size(); ++a) {
      auto x = probes.x(a);
      std::copy(active[a].x.begin(), active[a].x.end(), x.begin());
      const std::size_t k = active[a].variable;
      if (active[a].edge_left > 0) {
        x[k] = 0.5 * (active[a].x[k] + active[a].feasible[k]);
      } else if (!active[a].predicted) {
        x[k] = std::clamp(x[k] + active[a].step, lo[k], hi[k]);
      }
    }
    evaluate_batch(problem, probes, 0, probes.size(), pool);
    spent += probes.size();
    std::vector<char> admitted(active.size(), 0);  // as the batch arrives; a pending verdict is resolved by the offer
    for (std::size_t a = 0; a < active.size(); ++a) {
      admitted[a] = probes.violation(a) == 0.0 && archive.would_admit(probes.f(a)) ? 1 : 0;
    }
    offer_resolving(problem, archive, probes, pool);
    std::vector<Search> next;
    for (std::size_t a = 0; a < active.size(); ++a) {
      Search s = std::move(active[a]);
      const double v = probes.violation(a);
      // A line search's first feasible point starts the bisection towards the edge (x holds the
      // last infeasible point); its last probe ends it on the feasible end.
      const bool edge_done = s.edge_left == 1;
      if (s.edge_left > 0 || (v == 0.0 && !s.predicted && edge_steps > 0)) {
        const auto x = probes.x(a);
        if (v == 0.0) {
          s.feasible.assign(x.begin(), x.end());
          s.feasible_admitted = admitted[a] != 0 && !probes.deferred_pending(a);
        } else {
          s.x.assign(x.begin(), x.end());
        }
        s.edge_left = s.edge_left > 0 ? s.edge_left - 1 : edge_steps;
        if (s.edge_left > 0) {
          next.push_back(std::move(s));
          continue;
        }
      }
      if (edge_done || v == 0.0) {  // feasible: the archive was offered it
        const bool admitted_here = edge_done ? s.feasible_admitted : admitted[a] != 0 && !probes.deferred_pending(a);
        if (!admitted_here || s.continuations == kContinuations) continue;
        const auto p = probes.x(a);
        const std::vector<double> x = edge_done ? s.feasible : std::vector<double>(p.begin(), p.end());
        for (std::size_t j = 0; j < dim; ++j) s.x[j] = std::clamp(x[j] + (x[j] - s.on_sheet[j]), lo[j], hi[j]);
        s.on_sheet = x;
        s.predicted = true;
        s.step = s.first_step;
        s.turned = false;
        s.steps_left = kRepairSteps;
        ++s.continuations;
        next.push_back(std::move(s));
        continue;
      }
      if (s.predicted) {  // the prediction left the sheet: correct it
        const auto x = probes.x(a);
        s.x.assign(x.begin(), x.end());
        s.violation = v;
        s.predicted = false;
        next.push_back(std::move(s));
        continue;
      }
      if (--s.steps_left == 0) continue;
      if (v < s.violation) {
        const auto x = probes.x(a);
        s.x.assign(x.begin(), x.end());
        s.violation = v;
        s.step *= 2.0;
        s.turned = true;
      } else {
        s.step *= s.turned ? -0.5 : -1.0;
        s.turned = true;
      }
      next.push_back(std::move(s));
    }
    active = std::move(next);
  }
  return spent;
}

// Bisection between the children a one-variable step (or a boundary mutation) made infeasible and
// their parents, along the variable that moved: the parent is feasible, so the interval holds the
// feasible set's edge. Searches from eligible children in random order, `steps` probes each,
// one batch per probe, until `budget` evaluations are spent; every probe is offered to the
// archive. Returns the evaluations spent.
std::size_t bisect_children(const Problem& problem, ParetoArchive& archive, const Population& children,
                            const std::vector<std::size_t>& moved, const std::vector<double>& moved_from,
                            std::size_t steps, std::size_t budget, RandomSource& rng, ThreadPool& pool) {
  const std::size_t dim = problem.dimension();
  std::vector<std::size_t> eligible;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const double v = children.violation(i);
    if (moved[i] < dim && v > 0.0 && std::isfinite(v)) eligible.push_back(i);
  }
  const std::size_t n = std::min(eligible.size(), std::max<std::size_t>(1, budget / steps));
  for (std::size_t k = 0; k < n; ++k) std::swap(eligible[k], eligible[k + rng.index(eligible.size() - k)]);
  struct Search {
    std::size_t child;
    double feasible;
    double infeasible;
  };
  std::vector<Search> active;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = eligible[k];
    active.push_back({i, moved_from[i], children.x(i)[moved[i]]});
  }
  std::size_t spent = 0;
  Population probes;
  for (std::size_t step = 0; step < steps && !active.empty() && spent < budget; ++step) {
    if (active.size() > budget - spent) active.resize(budget - spent);
    probes.reset(active.size(), dim, problem.objective_count());
    for (std::size_t a = 0; a < active.size(); ++a) {
      const auto c = children.x(active[a].child);
      auto x = probes.x(a);
      std::copy(c.begin(), c.end(), x.begin());
      x[moved[active[a].child]] = 0.5 * (active[a].feasible + active[a].infeasible);
    }
    evaluate_batch(problem, probes, 0, probes.size(), pool);
    spent += probes.size();
    offer_resolving(problem, archive, probes, pool);
    for (std::size_t a = 0; a < active.size(); ++a) {
      const double mid = probes.x(a)[moved[active[a].child]];
      (probes.violation(a) == 0.0 ? active[a].feasible : active[a].infeasible) = mid;
    }
  }
  return spent;
}

}  // namespace

std::size_t refine_front(const Problem& problem, ParetoArchive& archive, const FrontRefinementOptions& o,
                         RandomSource& rng, ThreadPool& pool, const RefinementObserver& observer) {
  validate(o);
  const auto& lo = problem.lower_bounds();
  const auto& hi = problem.upper_bounds();
  const std::size_t dim = problem.dimension();
  // The repair's evaluations come out of each round's children, so a round costs the same.
  const auto repair_budget = static_cast<std::size_t>(std::lround(o.repair_share * static_cast<double>(o.children_per_round)));
  const auto bisect_budget = static_cast<std::size_t>(std::lround(o.bisect_share * static_cast<double>(o.children_per_round)));
  const std::size_t n_children =
      o.children_per_round - std::min(repair_budget + bisect_budget, o.children_per_round - 1);
  Population children(n_children, dim, problem.objective_count());
  std::vector<std::size_t> moved(n_children, dim);  // the variable a step or a boundary mutation moved
  std::vector<double> moved_from(n_children, 0.0);  // and the parent's value of it
  std::vector<double> step_fraction(n_children, 0.0);  // an additive step's size, as a fraction of its range
  std::size_t evaluations = 0;
  for (std::size_t r = 0; r < o.rounds; ++r) {
    const Population& front = archive.members();
    if (front.size() == 0) break;
    const double t = o.rounds > 1 ? static_cast<double>(r) / static_cast<double>(o.rounds - 1) : 0.0;
    const double sigma = o.sigma_start * std::pow(o.sigma_end / o.sigma_start, t);
    const std::size_t nobj = front.objective_count();
    std::vector<std::size_t> ends(nobj, 0);
    for (std::size_t m = 0; m < nobj; ++m) {
      for (std::size_t i = 1; i < front.size(); ++i) {
        if (front.f(i)[m] < front.f(ends[m])[m]) ends[m] = i;
      }
    }
    const auto n_ends = static_cast<std::size_t>(std::lround(o.ends_share * static_cast<double>(n_children)));
    const auto near = o.extension_share > 0.0 ? nearest_members(front, ends, 3) : std::vector<std::vector<std::size_t>>{};
    const Gaps gaps = o.gap_share > 0.0 ? front_gaps(front) : Gaps{};
    for (std::size_t k = 0; k < n_children; ++k) {
      std::size_t p = k < n_ends ? ends[k % nobj] : (k - n_ends) % front.size();
      if (k >= n_ends && !gaps.order.empty() && rng.uniform() < o.gap_share) {
        const double at = rng.uniform() * gaps.cumulative_area.back();
        const auto g = std::min(static_cast<std::size_t>(std::upper_bound(gaps.cumulative_area.begin(),
                                                                          gaps.cumulative_area.end(), at) -
                                                         gaps.cumulative_area.begin()),
                                gaps.cumulative_area.size() - 1);
        p = gaps.order[g + rng.index(2)];
      }
      const auto parent = front.x(p);
      auto x = children.x(k);
      moved[k] = dim;
      step_fraction[k] = 0.0;
      if (k < n_ends && o.extension_share > 0.0 && rng.uniform() < o.extension_share && !near[k % nobj].empty()) {
        const auto other = front.x(near[k % nobj][rng.index(near[k % nobj].size())]);
        const double reach = 2.0 * (1.0 - rng.uniform());
        for (std::size_t j = 0; j < dim; ++j) x[j] = std::clamp(parent[j] + reach * (parent[j] - other[j]), lo[j], hi[j]);
        continue;
      }
      // One variable per child: along the front a step in one variable succeeds far more often
      // than a step in all of them at once.
      std::copy(parent.begin(), parent.end(), x.begin());
      const std::size_t j = rng.index(dim);
      const double step = sigma * (hi[j] - lo[j]) * rng.normal();
      moved[k] = j;
      moved_from[k] = parent[j];
      // Boundary mutation (Michalewicz): fronts of box-bounded problems often end on a bound.
      if (rng.uniform() < o.boundary_probability) {
        x[j] = step > 0.0 ? hi[j] : lo[j];
      } else if (o.relative_share > 0.0 && parent[j] != 0.0 && rng.uniform() < o.relative_share) {
        // The same draw as a relative step: exp(10 sigma N) scales the variable by about
        // 10 sigma of itself, which stays fine where the front lives at a small fraction of the range.
        x[j] = std::clamp(parent[j] * std::exp(10.0 * step / (hi[j] - lo[j])), lo[j], hi[j]);
      } else {
        x[j] = std::clamp(parent[j] + step, lo[j], hi[j]);
        step_fraction[k] = std::fabs(x[j] - parent[j]) / (hi[j] - lo[j]);
      }
    }
    evaluate_batch(problem, children, 0, children.size(), pool);
    offer_resolving(problem, archive, children, pool);
    const std::size_t repaired = repair_budget > 0 ? repair_children(problem, archive, children, moved, moved_from, step_fraction,
                                                                      o.repair_edge_steps, repair_budget, rng, pool)
                                                   : 0;
    // What the repair left of its share (it starts only from children a step made infeasible)
    // goes to the bisection.
    const std::size_t bisected =
        bisect_budget > 0 ? bisect_children(problem, archive, children, moved, moved_from, o.bisect_steps,
                                            bisect_budget + repair_budget - repaired, rng, pool)
                          : 0;
    evaluations += children.size() + repaired + bisected;
    if (observer) observer(r + 1, children.size() + repaired + bisected);
  }
  return evaluations;
}

}  // namespace fopid::optim
