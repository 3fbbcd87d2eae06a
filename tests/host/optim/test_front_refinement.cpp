// Front refinement on ZDT1 (Zitzler, Deb, Thiele 2000), whose Pareto front is known: f2 = 1 -
// sqrt(f1), reached with x2..x30 = 0, i.e. on the lower bound of 29 variables. Starting from a
// short NSGA-II run's archive, the refinement must move the archive towards that front (the
// exact front's hypervolume w.r.t. (1.1, 1.1) is 1.1^2 - 1/3 = 0.876667), keep it mutually
// non-dominated and inside the box, and give the same archive whatever the thread count.
#include "host/optim/front_refinement.hpp"

#include <gtest/gtest.h>

#include "common/hosted/input_error.hpp"
#include "host/optim/hypervolume.hpp"
#include "host/optim/make_random_source.hpp"
#include "host/optim/nsga2.hpp"
#include "host/optim/zdt.hpp"

using namespace fopid::optim;

namespace {

double hv(const Population& p) {
  std::vector<Point2> pts;
  for (std::size_t i = 0; i < p.size(); ++i) pts.push_back({p.f(i)[0], p.f(i)[1]});
  return hypervolume_2d(pts, {1.1, 1.1});
}

struct Outcome {
  double hv_before, hv_after;
  Population members;
};

Outcome run(std::size_t threads, std::size_t rounds) {
  const Zdt zdt1(1);
  auto rng = make_random_source("prng", 11);
  ThreadPool pool(threads);
  ParetoArchive archive(50, zdt1.dimension(), 2);
  Nsga2Options o;
  o.population = 40;
  o.generations = 20;
  run_nsga2(zdt1, o, *rng, pool, [&](const GenerationInfo& g) { archive.offer(g.evaluated); });
  const double before = hv(archive.members());
  FrontRefinementOptions r;
  r.rounds = rounds;
  r.children_per_round = 40;
  const std::size_t evaluations = refine_front(zdt1, archive, r, *rng, pool);
  EXPECT_EQ(evaluations, rounds * 40);
  return {before, hv(archive.members()), archive.members()};
}

}  // namespace

TEST(FrontRefinement, MovesAZdt1ArchiveTowardsTheKnownFront) {
  const Outcome a = run(1, 100);
  constexpr double kExactHv = 1.1 * 1.1 - 1.0 / 3.0;
  EXPECT_GT(a.hv_after, a.hv_before + 0.25 * (kExactHv - a.hv_before));  // a quarter of the gap or more
  EXPECT_LE(a.hv_after, kExactHv + 1e-12);
  const Zdt zdt1(1);
  for (std::size_t i = 0; i < a.members.size(); ++i) {
    for (std::size_t j = 0; j < zdt1.dimension(); ++j) {
      EXPECT_GE(a.members.x(i)[j], zdt1.lower_bounds()[j]);
      EXPECT_LE(a.members.x(i)[j], zdt1.upper_bounds()[j]);
    }
    for (std::size_t k = 0; k < a.members.size(); ++k) {
      const bool dominated = a.members.f(k)[0] <= a.members.f(i)[0] && a.members.f(k)[1] <= a.members.f(i)[1] &&
                             (a.members.f(k)[0] < a.members.f(i)[0] || a.members.f(k)[1] < a.members.f(i)[1]);
      EXPECT_FALSE(dominated) << i << " by " << k;
    }
  }
}

TEST(FrontRefinement, SameArchiveAtAnyThreadCount) {
  const Outcome a = run(1, 10), b = run(2, 10);
  EXPECT_EQ(a.members.all_objectives(), b.members.all_objectives());
}

TEST(FrontRefinement, RejectsBadOptions) {
  FrontRefinementOptions o;
  o.sigma_end = 2.0 * o.sigma_start;
  EXPECT_THROW(validate(o), fopid::hosted::InputError);
  o = {};
  o.ends_share = 1.5;
  EXPECT_THROW(validate(o), fopid::hosted::InputError);
  o = {};
  EXPECT_NO_THROW(validate(o));
}
