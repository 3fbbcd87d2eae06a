// This NSGA-II against pagmo2's nsga2 (2.18) with the same budget (pop 200, 150 generations,
// 30 200 evaluations), the same operators' parameters and the same problem code, over 10 seeds
// (and, for the AVR problem, pagmo2's MOEA/D at the same budget):
// median final hypervolume and median wall time of each, side by side.
//  - ZDT1 (n = 30): HV(1.1, 1.1) of the first front; both in canonical form (SBX + polynomial).
//    Parameters: pagmo's defaults (cr 0.95, eta_c 10, m 1/n, eta_m 50) for both, and ours with
//    Deb's (p_c 0.9, eta_c 20, eta_m 20).
//  - AVR FOPID (exact, the design core's evaluator): HV in the (wgc, PM) plane, reference (0, 0),
//    of the feasible non-dominated points.  pagmo's nsga2 has no constraint handling, so its
//    problem returns the objectives (1e3 + v, 1e3 + v) for a violation v > 0 (a penalty); ours
//    uses constraint-domination.  Both single-threaded.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/zdt.hpp>

#include "host/optim/front.hpp"
#include "host/optim/hypervolume.hpp"
#include "host/optim/nsga2.hpp"
#include "host/optim/prng_source.hpp"
#include "host/optim/statistics.hpp"
#include "host/optim/zdt.hpp"
#include "host/tune/avr_problem.hpp"

namespace {

using namespace fopid;
constexpr int kSeeds = 10;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<optim::Point2> nondominated(std::vector<optim::Point2> pts) {
  std::vector<optim::Point2> out;
  for (const auto& p : pts) {
    bool dom = false;
    for (const auto& q : pts) dom = dom || (q[0] <= p[0] && q[1] <= p[1] && (q[0] < p[0] || q[1] < p[1]));
    if (!dom) out.push_back(p);
  }
  return out;
}

// pagmo user-defined problem around any fopid_optim problem (penalty for infeasible points).
struct PagmoAdapter {
  const optim::Problem* p = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    std::vector<double> f(2);
    const double v = p->evaluate(x, f);
    if (v > 0.0) return {1e3 + v, 1e3 + v};
    return {f[0], f[1]};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {p->lower_bounds(), p->upper_bounds()};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
};

struct Outcome {
  double hv, wall_s;
};

Outcome run_ours(const optim::Problem& p, const optim::Nsga2Options& o, unsigned seed,
                 optim::Point2 ref) {
  optim::PrngSource rng(seed);
  optim::ThreadPool pool(1);
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = optim::run_nsga2(p, o, rng, pool);
  const double wall = seconds_since(t0);
  return {optim::hypervolume_2d(optim::first_front_points(r.population), ref), wall};
}

// One pagmo2 run of `algo` on a population of 200: hypervolume of its final front, wall time.
Outcome evolve(const optim::Problem& p, const pagmo::algorithm& algo, unsigned seed, optim::Point2 ref) {
  const auto t0 = std::chrono::steady_clock::now();
  pagmo::problem prob{PagmoAdapter{&p}};
  pagmo::population pop{prob, 200u, seed};
  pop = algo.evolve(pop);
  const double wall = seconds_since(t0);
  std::vector<optim::Point2> pts;
  for (const auto& f : pop.get_f()) {
    if (f[0] < 1e3) pts.push_back({f[0], f[1]});
  }
  return {optim::hypervolume_2d(nondominated(pts), ref), wall};
}

Outcome run_pagmo(const optim::Problem& p, double cr, double eta_c, double m, double eta_m,
                  unsigned seed, optim::Point2 ref) {
  return evolve(p, pagmo::algorithm{pagmo::nsga2(150u, cr, eta_c, m, eta_m, seed)}, seed, ref);
}

// pagmo2's MOEA/D (Tchebycheff decomposition, DE operators, its defaults) at the same budget:
// 150 generations of a population of 200.
Outcome run_pagmo_moead(const optim::Problem& p, unsigned seed, optim::Point2 ref) {
  return evolve(p, pagmo::algorithm{pagmo::moead(150u, "grid", "tchebycheff", 20u, 1.0, 0.5, 20.0, 0.9, 2u, true, seed)},
                seed, ref);
}

void report(benchmark::State& state, std::vector<Outcome> runs) {
  std::vector<double> hv, wall;
  for (const auto& r : runs) {
    hv.push_back(r.hv);
    wall.push_back(r.wall_s);
  }
  state.counters["median_hv"] = optim::quantile(hv, 0.5);
  state.counters["min_hv"] = optim::quantile(hv, 0.0);
  state.counters["max_hv"] = optim::quantile(hv, 1.0);
  state.counters["median_wall_ms"] = 1e3 * optim::quantile(wall, 0.5);
}

void BM_Zdt(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  const int who = static_cast<int>(state.range(1));  // 0 ours (Deb), 1 ours (pagmo params), 2 pagmo
  const optim::Zdt p(id);
  const double m = 1.0 / static_cast<double>(p.dimension());
  for (auto _ : state) {
    std::vector<Outcome> runs;
    for (unsigned s = 1; s <= kSeeds; ++s) {
      if (who == 2) {
        runs.push_back(run_pagmo(p, 0.95, 10.0, m, 50.0, s, {1.1, 1.1}));
      } else {
        optim::Nsga2Options o;
        if (who == 1) {
          o.canonical = {0.95, 10.0, 50.0, m};
        }
        runs.push_back(run_ours(p, o, s, {1.1, 1.1}));
      }
    }
    report(state, runs);
  }
  state.SetLabel(who == 2 ? "pagmo2 nsga2 (cr .95 eta_c 10 eta_m 50)"
                          : (who == 1 ? "fopid_optim (cr .95 eta_c 10 eta_m 50)"
                                      : "fopid_optim (Deb: pc .9 eta_c 20 eta_m 20)"));
}
BENCHMARK(BM_Zdt)
    ->ArgsProduct({{1, 2, 3, 4, 6}, {0, 1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Avr(benchmark::State& state) {
  // 0 ours canonical (pagmo's parameters), 1 pagmo, 2 ours canonical (Deb's parameters)
  const int who = static_cast<int>(state.range(0));
  const tune::AvrProblem p(design::ControllerKind::fopid, {0, 0, 0, 0, 0}, {10, 10, 10, 2, 2}, {},
                           {}, {});
  for (auto _ : state) {
    std::vector<Outcome> runs;
    for (unsigned s = 1; s <= kSeeds; ++s) {
      if (who == 3) {
        runs.push_back(run_pagmo_moead(p, s, {0.0, 0.0}));
      } else if (who == 1) {
        runs.push_back(run_pagmo(p, 0.95, 10.0, 0.2, 50.0, s, {0.0, 0.0}));
      } else {
        optim::Nsga2Options o;
        if (who == 0) o.canonical = {0.95, 10.0, 50.0, 0.2};
        runs.push_back(run_ours(p, o, s, {0.0, 0.0}));
      }
    }
    report(state, runs);
  }
  state.SetLabel(who == 3   ? "pagmo2 moead (penalty, tchebycheff, its defaults)"
                 : who == 1 ? "pagmo2 nsga2 (penalty, cr .95 eta_c 10 eta_m 50)"
                 : who == 0 ? "fopid_optim (constraint-domination, cr .95 eta_c 10 eta_m 50)"
                            : "fopid_optim (constraint-domination, Deb pc .9 eta_c 20 eta_m 20)");
}
BENCHMARK(BM_Avr)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
