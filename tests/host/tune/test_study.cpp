#include "host/tune/study.hpp"
#include "host/tune/tune_run.hpp"

#include <gtest/gtest.h>

using namespace fopid;

TEST(Study, ArmsSeedsAndPairwiseTests) {
  tune::TuneConfig c;
  c.controller = design::ControllerKind::pid;
  c.nsga2.population = 12;
  c.nsga2.generations = 3;
  c.nsga2.gamultiobj.elite_count = 2;
  c.threads = 2;
  ASSERT_NO_THROW(tune::finalise_config(c));
  const auto r = tune::run_study(c, {"henon", "prng"}, {0.2, 0.8}, 3);
  ASSERT_EQ(r.arms.size(), 4u);
  for (const auto& a : r.arms) EXPECT_EQ(a.hypervolume.size(), 3u);
  const auto j = tune::study_json(c, r);
  EXPECT_EQ(j["arms"].size(), 4u);
  EXPECT_EQ(j["pairwise"].size(), 6u);
  for (const auto& t : j["pairwise"]) {
    EXPECT_DOUBLE_EQ(t["u_a"].get<double>() + t["u_b"].get<double>(), 9.0);
    EXPECT_GE(t["p_two_sided"].get<double>(), 0.0);
    EXPECT_LE(t["p_two_sided"].get<double>(), 1.0);
  }
  // Run k of an arm is the tune run with seed k and the final population's front: reproduce one.
  tune::TuneConfig one = c;
  one.archive_size = 0;
  one.rng = "prng";
  one.seed = 2;
  one.nsga2.gamultiobj.crossover_fraction = 0.8;
  EXPECT_EQ(tune::run_tune(one).hypervolume_per_generation.back(), r.arms[3].hypervolume[1]);
  const std::string csv = tune::study_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "arm,rng,cr,seed,hypervolume");
}
