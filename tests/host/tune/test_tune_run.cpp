#include "host/tune/tune_run.hpp"

#include <gtest/gtest.h>

#include "host/tune/pareto_csv.hpp"

using namespace fopid;

namespace {

tune::TuneConfig small(std::size_t threads, const char* rng) {
  tune::TuneConfig c;
  c.rng = rng;
  c.seed = 5;
  c.nsga2.population = 24;
  c.nsga2.generations = 6;
  c.nsga2.gamultiobj.elite_count = 4;
  c.threads = threads;
  EXPECT_NO_THROW(tune::finalise_config(c));
  return c;
}

}  // namespace

TEST(TuneRun, PidFrontIsByteIdenticalAcrossThreadCounts) {
  for (const char* rng : {"henon", "prng"}) {
    auto c1 = small(1, rng), c2 = small(2, rng);
    c1.controller = c2.controller = design::ControllerKind::pid;
    c1.lower = c2.lower = {};
    c1.upper = c2.upper = {};
    ASSERT_NO_THROW(tune::finalise_config(c1));
    ASSERT_NO_THROW(tune::finalise_config(c2));
    const auto a = tune::run_tune(c1);
    const auto b = tune::run_tune(c2);
    EXPECT_EQ(tune::pareto_csv(a.front), tune::pareto_csv(b.front)) << rng;
    EXPECT_EQ(a.hypervolume_per_generation, b.hypervolume_per_generation);
  }
}

TEST(TuneRun, HypervolumeIsRecordedPerGeneration) {
  const auto r = tune::run_tune(small(2, "henon"));
  ASSERT_EQ(r.hypervolume_per_generation.size(), 7u);
  // With the Pareto-fraction cap inner front points can be dropped, so HV is not monotone; the
  // re-evaluated final front must match the last recorded value.
  EXPECT_NEAR(tune::front_hypervolume(r.front), r.hypervolume_per_generation.back(),
              1e-9 * r.hypervolume_per_generation.back());
  EXPECT_EQ(r.evaluations, 24u + 6u * 20u);
  for (const auto& row : r.front) {
    EXPECT_TRUE(row.report.closed_loop_stable);
    EXPECT_GT(row.report.pm_deg, 0.0);
  }
}

TEST(TuneRun, DominanceCheck) {
  std::vector<tune::FrontRow> front(1, tune::FrontRow{});
  front[0].report.wgc_rad_s = 10.0;
  front[0].report.pm_deg = 50.0;
  EXPECT_TRUE(tune::front_dominates(front, 9.0, 50.0));
  EXPECT_TRUE(tune::front_dominates(front, 10.0, 49.0));
  EXPECT_FALSE(tune::front_dominates(front, 10.0, 50.0));  // equal is not dominated
  EXPECT_FALSE(tune::front_dominates(front, 11.0, 10.0));
}

// The archive holds every feasible non-dominated candidate evaluated, the final population's
// members included, so its front is never worse than that population's first front, it is
// mutually non-dominated, and it respects its capacity.
TEST(TuneRun, ArchiveFrontContainsAtLeastTheFinalPopulationsFront) {
  auto with_archive = small(2, "henon");
  with_archive.nsga2.population = 40;
  with_archive.nsga2.generations = 12;
  with_archive.archive_size = 30;
  auto without = with_archive;
  without.archive_size = 0;
  const auto a = tune::run_tune(with_archive);
  const auto p = tune::run_tune(without);
  EXPECT_GE(tune::front_hypervolume(a.front), tune::front_hypervolume(p.front));
  EXPECT_LE(a.front.size(), 30u);
  EXPECT_GT(a.front.size(), p.front.size());
  for (const auto& r : a.front) {
    EXPECT_FALSE(tune::front_dominates(a.front, r.report.wgc_rad_s, r.report.pm_deg));
  }
  // The per-generation hypervolume of the archive never decreases: a member leaves only when a
  // dominating candidate enters or by thinning; thinning keeps the ends, so with a capacity
  // above the front size it is monotone.
  auto big = with_archive;
  big.archive_size = 100000;
  const auto b = tune::run_tune(big);
  for (std::size_t g = 1; g < b.hypervolume_per_generation.size(); ++g) {
    EXPECT_GE(b.hypervolume_per_generation[g], b.hypervolume_per_generation[g - 1]) << g;
  }
  EXPECT_NEAR(tune::front_hypervolume(b.front), b.hypervolume_per_generation.back(),
              1e-9 * b.hypervolume_per_generation.back());
}
