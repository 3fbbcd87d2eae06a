#include "host/tune/tune_config.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "common/hosted/input_error.hpp"

using namespace fopid;

namespace {

struct Refusal {
  std::string field, message;
};

// The field and message of the configuration's error; empty when it is usable.
Refusal error_of(void (*edit)(tune::TuneConfig&)) {
  tune::TuneConfig c;
  edit(c);
  try {
    tune::finalise_config(c);
  } catch (const hosted::InputError& e) {
    return {e.field(), e.what()};
  }
  return {};
}

bool mentions(const Refusal& r, const std::string& what) { return r.message.find(what) != std::string::npos; }
bool names(const Refusal& r, const std::string& field) { return r.field == field; }

}  // namespace

TEST(TuneConfig, DefaultsAreThePapersSetting) {
  tune::TuneConfig c;
  ASSERT_NO_THROW(tune::finalise_config(c));
  EXPECT_EQ(c.rng, "henon");
  EXPECT_EQ(c.nsga2.operators, optim::OperatorSet::gamultiobj);
  EXPECT_EQ(c.nsga2.population, 200u);
  EXPECT_EQ(c.nsga2.generations, 150u);
  EXPECT_EQ(c.nsga2.gamultiobj.elite_count, 30u);
  EXPECT_DOUBLE_EQ(c.nsga2.gamultiobj.pareto_fraction, 0.35);
  EXPECT_EQ(c.lower, (std::vector<double>{0, 0, 0, 0, 0}));
  EXPECT_EQ(c.upper, (std::vector<double>{10, 10, 10, 2, 2}));
  EXPECT_EQ(c.eval.approx.method, design::Approx::exact);
}

TEST(TuneConfig, BadInputNamesTheField) {
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) { c.nsga2.population = 3; }), "population"));
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) { c.nsga2.generations = 0; }), "generations"));
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) { c.rng = "mersenne"; }), "rng"));
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) {
                      c.discrete = realize::DiscreteOptions{};
                      c.lower = {0, 0, 0, 0, 0};
                      c.upper = {10, 10, 10, 2, 1};
                    }),
                    "bounds"))
      << "the runtime realises lambda <= 1";
  EXPECT_TRUE(mentions(error_of([](tune::TuneConfig& c) {
                         c.lower = {0, 0, 5, 0, 0};
                         c.upper = {10, 10, 1, 2, 2};
                       }),
                       "kd bounds are reversed"));
  EXPECT_TRUE(mentions(error_of([](tune::TuneConfig& c) {
                         c.lower = {0, 0, 0, 0, 0};
                         c.upper = {10, std::numeric_limits<double>::infinity(), 10, 2, 2};
                       }),
                       "not finite"));
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) {
                      c.lower = {0, 0, 0};
                      c.upper = {1, 1, 1};
                    }),
                    "bounds"));
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) { c.nsga2.gamultiobj.crossover_fraction = 2; }),
                    "gamultiobj.crossover_fraction"));
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) { c.nsga2.gamultiobj.elite_count = 200; }),
                    "gamultiobj.elite_count"));
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) { c.constraints.max_ms = 0.5; }), "constraints.max_ms"));
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) { c.nsga2.log_variables = {1, 3}; }), "log_variables"))
      << "lambda is not a gain";
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) { c.nsga2.log_share = 1.5; }), "log_share"));
}

// A configuration that names no log variables draws all three gains; one that names some keeps them.
TEST(TuneConfig, LogDrawsTheGains) {
  tune::TuneConfig c;
  tune::finalise_config(c);
  EXPECT_EQ(c.nsga2.log_variables, (std::vector<std::size_t>{0, 1, 2}));
  tune::TuneConfig k;
  k.nsga2.log_variables = {0, 1};
  tune::finalise_config(k);
  EXPECT_EQ(k.nsga2.log_variables, (std::vector<std::size_t>{0, 1}));
}

TEST(TuneConfig, MessagesSpeakOfFieldsNotFlags) {
  const Refusal r = error_of([](tune::TuneConfig& c) { c.nsga2.population = 3; });
  EXPECT_TRUE(mentions(r, "`population` must be >= 4")) << r.message;
  EXPECT_EQ(r.message.find("--"), std::string::npos) << "the library knows no flags: " << r.message;
  const Refusal ts = error_of([](tune::TuneConfig& c) {
    c.discrete = realize::DiscreteOptions{};
    c.discrete->ts_s = 0.0;
  });
  EXPECT_TRUE(names(ts, "ts_s")) << ts.field;
}

// The noise gain exists only for the deployed controller; the objective list is one of two.
TEST(TuneConfig, TheNoiseObjectiveNeedsTheDeployedController) {
  const Refusal ideal = error_of([](tune::TuneConfig& c) { c.objectives = tune::ObjectiveSet::wgc_pm_noise; });
  EXPECT_TRUE(names(ideal, "objectives")) << ideal.field;
  EXPECT_TRUE(mentions(ideal, "`discrete`")) << ideal.message;
  EXPECT_TRUE(error_of([](tune::TuneConfig& c) {
                c.objectives = tune::ObjectiveSet::wgc_pm_noise;
                c.discrete = realize::DiscreteOptions{};
                c.eval.approx.method = design::Approx::oustaloup;
                c.eval.approx.wh_rad_s = 100.0;
              }).field.empty());
  EXPECT_EQ(tune::objective_set_from_string("wgc,pm,noise"), tune::ObjectiveSet::wgc_pm_noise);
  EXPECT_EQ(tune::objective_set_from_string("wgc,pm"), tune::ObjectiveSet::wgc_pm);
  for (const char* bad : {"noise", "wgc,noise", "pm,wgc", "wgc,pm,noise,", ""}) {
    try {
      (void)tune::objective_set_from_string(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const hosted::InputError& e) {
      EXPECT_EQ(e.field(), "objectives");
    }
  }
}

// A list of operator sets is cycled over the restarts; more sets than restarts is a mistake.
TEST(TuneConfig, RestartOperatorsAreCheckedAgainstTheRestarts) {
  const Refusal many = error_of([](tune::TuneConfig& c) {
    c.archive_size = 20;
    c.restarts = 1;
    c.restart_operators = {optim::OperatorSet::gamultiobj, optim::OperatorSet::canonical};
  });
  EXPECT_TRUE(names(many, "restart_operators")) << many.field;
  EXPECT_TRUE(mentions(many, "2 operator sets for 1 `restarts`")) << many.message;
  EXPECT_TRUE(error_of([](tune::TuneConfig& c) {
                c.archive_size = 20;
                c.restarts = 2;
                c.restart_operators = {optim::OperatorSet::gamultiobj, optim::OperatorSet::canonical};
              }).field.empty());
  // Each set's own options are checked: gamultiobj's elite count against the population.
  EXPECT_TRUE(names(error_of([](tune::TuneConfig& c) {
                      c.archive_size = 20;
                      c.restarts = 2;
                      c.nsga2.operators = optim::OperatorSet::canonical;
                      c.nsga2.population = 20;
                      c.nsga2.gamultiobj.elite_count = 30;
                      c.restart_operators = {optim::OperatorSet::canonical, optim::OperatorSet::gamultiobj};
                    }),
                    "gamultiobj.elite_count"));
}
