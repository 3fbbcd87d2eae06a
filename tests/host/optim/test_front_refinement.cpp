// Front refinement on ZDT1 (Zitzler, Deb, Thiele 2000), whose Pareto front is known: f2 = 1 -
// sqrt(f1), reached with x2..x30 = 0, i.e. on the lower bound of 29 variables. Starting from a
// short NSGA-II run's archive, the refinement must move the archive towards that front (the
// exact front's hypervolume w.r.t. (1.1, 1.1) is 1.1^2 - 1/3 = 0.876667), keep it mutually
// non-dominated and inside the box, and give the same archive whatever the thread count.
#include "host/optim/front_refinement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "common/hosted/input_error.hpp"
#include "host/optim/box_problem.hpp"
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
  o.gap_share = 1.5;
  EXPECT_THROW(validate(o), fopid::hosted::InputError);
  o = {};
  o.repair_share = 1.0;  // a round needs one child to start a search from
  EXPECT_THROW(validate(o), fopid::hosted::InputError);
  o = {};
  o.repair_share = 0.5;
  o.bisect_share = 0.5;  // together they leave no child
  EXPECT_THROW(validate(o), fopid::hosted::InputError);
  o.bisect_share = -0.1;
  EXPECT_THROW(validate(o), fopid::hosted::InputError);
  o.bisect_share = std::nan("");
  EXPECT_THROW(validate(o), fopid::hosted::InputError);
  o = {};
  EXPECT_NO_THROW(validate(o));
  const auto field = [](const FrontRefinementOptions& bad) {
    try {
      validate(bad);
    } catch (const fopid::hosted::InputError& e) {
      return e.field();
    }
    return std::string("accepted");
  };
  o.bisect_steps = 0;
  EXPECT_EQ(field(o), "refinement.bisect_steps");
  o.bisect_steps = 53;
  EXPECT_EQ(field(o), "refinement.bisect_steps");
  o.bisect_steps = 52;
  EXPECT_EQ(field(o), "accepted");
  o.repair_edge_steps = 53;
  EXPECT_EQ(field(o), "refinement.repair_edge_steps");
  o.repair_edge_steps = 0;
  EXPECT_EQ(field(o), "accepted");
}

namespace {

// Records every point it evaluates; its objectives put each child behind the archive, so one round
// leaves the archive as it was and every child is seen.
class Recorder final : public Problem {
 public:
  std::size_t dimension() const override { return 3; }
  std::size_t objective_count() const override { return 2; }
  const std::vector<double>& lower_bounds() const override { return lo_; }
  const std::vector<double>& upper_bounds() const override { return hi_; }
  double evaluate(std::span<const double> x, std::span<double> f) const override {
    const std::lock_guard<std::mutex> lock(mutex_);
    seen.emplace_back(x.begin(), x.end());
    f[0] = 100.0;
    f[1] = 100.0;
    return 0.0;
  }
  mutable std::vector<std::vector<double>> seen;

 private:
  std::vector<double> lo_{0, 0, 0}, hi_{10, 10, 10};
  mutable std::mutex mutex_;
};

// Five members on a line in decision space, f = (i, 10 - i): the ends are members 1 and 5 and
// the members nearest to each are its neighbours on the line. x1 = 0.001 i is where a front at a
// small fraction of the range lives.
ParetoArchive line_archive() {
  Population p(5, 3, 2);
  for (std::size_t k = 0; k < 5; ++k) {
    const double i = static_cast<double>(k + 1);
    p.x(k)[0] = 3.0 + 0.5 * i;
    p.x(k)[1] = 0.001 * i;
    p.x(k)[2] = 2.0;
    p.f(k)[0] = i;
    p.f(k)[1] = 10.0 - i;
    p.violation(k) = 0.0;
  }
  ParetoArchive a(10, 3, 2);
  a.offer(p);
  return a;
}

std::vector<std::vector<double>> children_of(FrontRefinementOptions o) {
  const Recorder problem;
  ParetoArchive archive = line_archive();
  auto rng = make_random_source("prng", 3);
  ThreadPool pool(1);
  o.rounds = 1;
  o.children_per_round = 400;
  refine_front(problem, archive, o, *rng, pool);
  return problem.seen;
}

}  // namespace

// Extension: every end child lies beyond its end on the line through the end and one of its three
// nearest members (clipped to the box), at most twice that member's distance away: below x0 = 3.5 for the end at
// member 1, above 5.5 for member 5, never further than 3 * 0.5 * 2 = 3 from it.
TEST(FrontRefinement, ExtensionExtrapolatesBeyondTheEndsAlongTheFront) {
  FrontRefinementOptions o;
  o.ends_share = 1.0;
  o.extension_share = 1.0;
  const auto seen = children_of(o);
  ASSERT_EQ(seen.size(), 400u);
  std::size_t low = 0, high = 0;
  for (const auto& x : seen) {
    EXPECT_EQ(x[2], 2.0);
    // On the line x0 - 3 = 500 x1, x1 clipped to its lower bound 0 below the end at member 1.
    EXPECT_NEAR(x[1], std::max(0.0, (x[0] - 3.0) / 500.0), 1e-12) << "off the line: " << x[0] << ", " << x[1];
    if (x[0] < 3.5) {
      EXPECT_GE(x[0], 3.5 - 3.0);
      ++low;
    } else {
      EXPECT_GT(x[0], 5.5);
      EXPECT_LE(x[0], 5.5 + 3.0);
      ++high;
    }
  }
  EXPECT_EQ(low, 200u);
  EXPECT_EQ(high, 200u);
}

// Relative steps keep a variable near 0.001 within a factor of a few of itself; steps of 5 % of the
// [0, 10] range (sigma_start) throw it about 0.5 away.
TEST(FrontRefinement, RelativeStepsFollowAVariableAtASmallFractionOfItsRange) {
  FrontRefinementOptions o;
  o.boundary_probability = 0.0;
  o.relative_share = 1.0;
  std::size_t moved = 0;
  for (const auto& x : children_of(o)) {
    const double k = std::round((x[0] - 3.0) / 0.5);  // x0 unchanged: the member's index
    if (x[0] != 3.0 + 0.5 * k || x[1] == 0.001 * k) continue;
    ++moved;
    EXPECT_GT(x[1], 0.0);
    EXPECT_LT(x[1], 0.001 * k * std::exp(0.5 * 6.0)) << "a step beyond 6 standard deviations";
  }
  EXPECT_GT(moved, 50u);
  o.relative_share = 0.0;
  std::size_t far = 0;
  moved = 0;
  for (const auto& x : children_of(o)) {
    const double k = std::round((x[0] - 3.0) / 0.5);
    if (x[0] != 3.0 + 0.5 * k || x[1] == 0.001 * k) continue;
    ++moved;
    if (x[1] > 0.05) ++far;
  }
  EXPECT_GT(far, moved / 4);
}

namespace {

// Feasible only on the band |x1 - x0| <= 0.05 of [0, 10]^2; off it the violation is 3 (a discrete
// failure, as the AVR problem's instability counts 1 + its right-half-plane poles) plus the
// distance to the band. Every feasible point is on the front f = (x0, 10 - x0). A one-variable step
// of 5 % of the range (0.5) leaves the band unless it is below 0.05, about one in twelve.
class Band final : public Problem {
 public:
  std::size_t dimension() const override { return 2; }
  std::size_t objective_count() const override { return 2; }
  const std::vector<double>& lower_bounds() const override { return lo_; }
  const std::vector<double>& upper_bounds() const override { return hi_; }
  double evaluate(std::span<const double> x, std::span<double> f) const override {
    f[0] = x[0];
    f[1] = 10.0 - x[0];
    const double off = std::fabs(x[1] - x[0]) - 0.05;
    const double v = off > 0.0 ? 3.0 + off : 0.0;
    const std::lock_guard<std::mutex> lock(mutex_);
    ++evaluations;
    if (v == 0.0) ++feasible;
    seen.emplace_back(x.begin(), x.end());
    return v;
  }
  mutable std::size_t evaluations = 0, feasible = 0;
  mutable std::vector<std::vector<double>> seen;  // in evaluation order (in order on one thread)

 private:
  std::vector<double> lo_{0, 0}, hi_{10, 10};
  mutable std::mutex mutex_;
};

struct BandOutcome {
  std::size_t evaluations_returned, evaluations, feasible;
};

// An archive of `capacity` holding one feasible member, x = (x0, x1) with objectives (f0, f1).
ParetoArchive one_member(double x0, double x1, double f0, double f1, std::size_t capacity) {
  Population start(1, 2, 2);
  start.x(0)[0] = x0;
  start.x(0)[1] = x1;
  start.f(0)[0] = f0;
  start.f(0)[1] = f1;
  start.violation(0) = 0.0;
  ParetoArchive archive(capacity, 2, 2);
  archive.offer(start);
  return archive;
}

// An archive holding the one band point (5, 5).
ParetoArchive band_centre() { return one_member(5.0, 5.0, 5.0, 5.0, 1000); }

// Five rounds of 100 children, every step of the same size, no boundary mutation.
FrontRefinementOptions five_even_rounds() {
  FrontRefinementOptions o;
  o.rounds = 5;
  o.children_per_round = 100;
  o.sigma_end = o.sigma_start;
  o.boundary_probability = 0.0;
  return o;
}

BandOutcome refine_band(double repair_share) {
  const Band band;
  ParetoArchive archive = band_centre();
  auto rng = make_random_source("prng", 5);
  ThreadPool pool(2);
  FrontRefinementOptions o = five_even_rounds();
  o.repair_share = repair_share;
  const std::size_t n = refine_front(band, archive, o, *rng, pool);
  return {n, band.evaluations, band.feasible};
}

}  // namespace

// The line searches walk the children a step in x0 threw off the band back onto it along x1: at
// the same budget they find several times the feasible points one-variable steps find alone.
TEST(FrontRefinement, RepairWalksStepsThatLeaveAThinBandBackOntoIt) {
  const BandOutcome plain = refine_band(0.0), repaired = refine_band(0.4);
  EXPECT_EQ(plain.evaluations_returned, 500u);
  EXPECT_EQ(plain.evaluations, 500u);
  EXPECT_EQ(repaired.evaluations_returned, repaired.evaluations);
  EXPECT_LE(repaired.evaluations, 500u);
  EXPECT_GE(repaired.evaluations, 5u * 60u);
  EXPECT_LT(plain.feasible, 100u);
  EXPECT_GT(repaired.feasible, 3u * plain.feasible) << plain.feasible << " without repair";
}

// Every point of the band is on the front, so every repaired point is admitted and its search
// continues along the band: one round on one thread (the children come first, as one batch), from
// one member at (5, 5), reaches points of the band more than twice as far from it as the longest
// step any child of that round took (each child moves one variable once; a repair without
// continuation stays within that step in x0).
TEST(FrontRefinement, RepairContinuesAlongTheBandItFound) {
  const Band band;
  ParetoArchive archive = band_centre();
  auto rng = make_random_source("prng", 5);
  ThreadPool pool(1);
  FrontRefinementOptions o;
  o.rounds = 1;
  o.children_per_round = 200;
  o.ends_share = 0.0;
  o.boundary_probability = 0.0;
  o.repair_share = 0.75;  // 50 children, 150 evaluations of repair
  refine_front(band, archive, o, *rng, pool);
  ASSERT_GT(band.seen.size(), 50u);
  double longest_step = 0.0, farthest = 0.0;
  for (std::size_t k = 0; k < 50; ++k) {  // the children: one variable moved from (5, 5)
    longest_step = std::max({longest_step, std::fabs(band.seen[k][0] - 5.0), std::fabs(band.seen[k][1] - 5.0)});
  }
  const Population& m = archive.members();
  ASSERT_GT(m.size(), 5u);
  for (std::size_t i = 0; i < m.size(); ++i) farthest = std::max(farthest, std::fabs(m.x(i)[0] - 5.0));
  EXPECT_GT(longest_step, 0.0);
  EXPECT_GT(farthest, 2.0 * longest_step) << farthest << " against a child's step of " << longest_step;
}

// A front with one wide gap, between (2, 8) and (10, 0): its rectangle holds 64 of the 66 units of
// area between neighbours, so nearly every gap child is a step from one of its two edges.
TEST(FrontRefinement, GapChildrenStepFromTheEdgesOfTheWidestGap) {
  Population p(4, 3, 2);
  const double f0[] = {0.0, 1.0, 2.0, 10.0};
  for (std::size_t k = 0; k < 4; ++k) {
    p.x(k)[0] = p.x(k)[1] = static_cast<double>(k + 1);  // x0 and x1 name the member
    p.x(k)[2] = 5.0;
    p.f(k)[0] = f0[k];
    p.f(k)[1] = 10.0 - f0[k];
    p.violation(k) = 0.0;
  }
  ParetoArchive archive(10, 3, 2);
  archive.offer(p);
  const Recorder problem;
  auto rng = make_random_source("prng", 9);
  ThreadPool pool(1);
  FrontRefinementOptions o;
  o.rounds = 1;
  o.children_per_round = 400;
  o.ends_share = 0.0;
  o.boundary_probability = 0.0;
  o.gap_share = 1.0;
  refine_front(problem, archive, o, *rng, pool);
  std::size_t edges = 0, counted = 0;
  for (const auto& x : problem.seen) {
    if (x[0] != x[1]) continue;  // x0 or x1 stepped; otherwise x2 was, and x0 names the parent
    ++counted;
    if (x[0] == 3.0 || x[0] == 4.0) ++edges;
  }
  EXPECT_GT(counted, 100u);
  EXPECT_GT(edges, counted * 9 / 10) << edges << " of " << counted;
}

namespace {

// One best point: f = (-x0, x1) on [0, 10]^2, feasible where x0 <= kEdge (violation 1 + the
// overshoot, a discrete part as the AVR problem's). The front is the single point (kEdge, 0); a
// run's distance to it is kEdge minus the best feasible x0 it evaluated.
constexpr double kEdge = 7.3137;

class Edge final : public Problem {
 public:
  std::size_t dimension() const override { return 2; }
  std::size_t objective_count() const override { return 2; }
  const std::vector<double>& lower_bounds() const override { return lo_; }
  const std::vector<double>& upper_bounds() const override { return hi_; }
  double evaluate(std::span<const double> x, std::span<double> f) const override {
    f[0] = -x[0];
    f[1] = x[1];
    const double v = x[0] > kEdge ? 1.0 + (x[0] - kEdge) : 0.0;
    const std::lock_guard<std::mutex> lock(mutex_);
    ++evaluations;
    if (v == 0.0) best_x0 = std::max(best_x0, x[0]);
    return v;
  }
  mutable std::size_t evaluations = 0;
  mutable double best_x0 = 0.0;

 private:
  std::vector<double> lo_{0, 0}, hi_{10, 10};
  mutable std::mutex mutex_;
};

struct EdgeOutcome {
  std::size_t evaluations;
  double distance;
};

// Five rounds of 100 from the member (5, 0); `repair_share` and `boundary_probability` as given.
EdgeOutcome refine_edge(double bisect_share, double repair_share = 0.0, double boundary_probability = 0.1) {
  const Edge edge;
  ParetoArchive archive = one_member(5.0, 0.0, -5.0, 0.0, 10);
  auto rng = make_random_source("prng", 3);
  ThreadPool pool(2);
  FrontRefinementOptions o;
  o.rounds = 5;
  o.children_per_round = 100;
  o.bisect_share = bisect_share;
  o.repair_share = repair_share;
  o.boundary_probability = boundary_probability;
  const std::size_t n = refine_front(edge, archive, o, *rng, pool);
  EXPECT_EQ(n, edge.evaluations);
  return {n, kEdge - edge.best_x0};
}

}  // namespace

// Steps from the best member overshoot the edge as often as they approach it; bisecting each
// overshoot back towards its parent ends within 2^-6 of the step from the edge (6 probes, the
// default). At the same budget the bisecting run ends two orders of magnitude closer to the front.
TEST(FrontRefinement, BisectionTurnsStepsThatOvershootAFeasibilityEdgeIntoPointsAtIt) {
  const EdgeOutcome plain = refine_edge(0.0), bisected = refine_edge(0.3);
  EXPECT_EQ(plain.evaluations, 500u);
  EXPECT_LE(bisected.evaluations, 500u);
  EXPECT_GE(bisected.evaluations, 5u * 70u);
  // Plain steps do approach the edge from 5 (the comparison is not with a run that stood still).
  EXPECT_LT(plain.distance, 0.1 * (kEdge - 5.0));
  EXPECT_LT(bisected.distance, 0.01 * plain.distance) << plain.distance << " without bisection";
}

namespace {

// f = (-x0, -x1) on [0, 10]^2, feasible where x0 + x1 <= 10 (violation 1 + the excess): the front
// is the whole constraint line, and every feasible point off it is dominated by one on it.
class Simplex final : public BoxProblem {
 public:
  Simplex() : BoxProblem({0, 0}, {10, 10}, 2) {}
  double evaluate(std::span<const double> x, std::span<double> f) const override {
    f[0] = -x[0];
    f[1] = -x[1];
    const double excess = x[0] + x[1] - 10.0;
    return excess > 0.0 ? 1.0 + excess : 0.0;
  }
};

// Mean distance below the line x0 + x1 = 10 of the archive's members after repair-only rounds
// from (5, 5), and how many members there are.
std::pair<double, std::size_t> simplex_repair(std::size_t edge_steps) {
  const Simplex problem;
  ParetoArchive archive = one_member(5.0, 5.0, -5.0, -5.0, 1000);
  auto rng = make_random_source("prng", 11);
  ThreadPool pool(2);
  FrontRefinementOptions o = five_even_rounds();
  o.ends_share = 0.0;
  o.repair_share = 0.6;
  o.repair_edge_steps = edge_steps;
  refine_front(problem, archive, o, *rng, pool);
  const Population& m = archive.members();
  double gap = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) gap += 10.0 - m.x(i)[0] - m.x(i)[1];
  return {gap / static_cast<double>(m.size()), m.size()};
}

}  // namespace

// A repair search's first feasible point lies up to its (doubled) step inside the constraint;
// bisecting 8 times towards the infeasible point before it ends the search within 2^-8 of that
// step from the edge, where this front lies, so the archive's members end two orders of
// magnitude closer to it.
TEST(FrontRefinement, RepairEdgeStepsEndSearchesOnTheConstraint) {
  const auto [plain_gap, plain_members] = simplex_repair(0);
  const auto [edge_gap, edge_members] = simplex_repair(8);
  ASSERT_GT(plain_members, 10u);
  ASSERT_GT(edge_members, 10u);
  EXPECT_GT(plain_gap, 0.0);
  EXPECT_LT(edge_gap, 0.01 * plain_gap) << plain_gap << " without the edge steps";
}

// The bisection spends what the repair leaves: where no child can start a repair (every step a
// boundary mutation), a split of 0.3 repair and 0.3 bisection runs as a bisection share of 0.6.
TEST(FrontRefinement, BisectionSpendsWhatTheRepairLeaves) {
  const EdgeOutcome split = refine_edge(0.3, 0.3, 1.0), bisect_only = refine_edge(0.6, 0.0, 1.0);
  EXPECT_EQ(split.evaluations, bisect_only.evaluations);
  EXPECT_EQ(split.distance, bisect_only.distance);
  // The repair's share was not dropped: 40 children and 30 bisection probes a round make 350.
  EXPECT_GT(split.evaluations, 5u * 70u);
}
