#include "host/tune/tune_config.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <numbers>

#include "host/design/input_error.hpp"
#include "host/optim/make_random_source.hpp"
#include "host/tune/run_budget.hpp"
#include "host/optim/problem.hpp"
#include "host/realize/discrete_options.hpp"

namespace fopid::tune {

optim::Nsga2Options TuneConfig::paper_nsga2_options() {
  optim::Nsga2Options o;
  o.population = 200;
  o.generations = 150;
  o.operators = optim::OperatorSet::gamultiobj;
  o.gamultiobj.elite_count = 30;
  o.gamultiobj.pareto_fraction = 0.35;
  o.gamultiobj.crossover_fraction = 0.8;
  return o;
}

const char* controller_name(design::ControllerKind kind) {
  return kind == design::ControllerKind::pid ? "pid" : "fopid";
}

std::vector<double> default_lower(design::ControllerKind kind) {
  return kind == design::ControllerKind::pid ? std::vector<double>{0, 0, 0}
                                             : std::vector<double>{0, 0, 0, 0, 0};
}

std::vector<double> default_upper(design::ControllerKind kind) {
  return kind == design::ControllerKind::pid ? std::vector<double>{10, 10, 10}
                                             : std::vector<double>{10, 10, 10, 2, 2};
}

std::vector<double> default_upper_discrete(design::ControllerKind kind) {
  return kind == design::ControllerKind::pid ? std::vector<double>{10, 10, 10}
                                             : std::vector<double>{10, 10, 10, 1, 1.999};
}

void finalise_config(TuneConfig& c) {
  using design::InputError;
  const auto& names = optim::random_source_names();
  if (std::find(names.begin(), names.end(), c.rng) == names.end()) {
    throw InputError("rng", fmt::format("`rng`: unknown source '{}' (henon, logistic, prng)", c.rng));
  }
  optim::validate(c.nsga2);
  if (c.threads < 1 || c.threads > 256) throw InputError("threads", "`threads` must be in 1..256");
  if (c.lower.empty() && c.upper.empty()) {
    c.lower = default_lower(c.controller);
    c.upper = c.discrete ? default_upper_discrete(c.controller) : default_upper(c.controller);
  }
  const std::size_t dim = c.controller == design::ControllerKind::pid ? 3 : 5;
  if (c.lower.size() != dim || c.upper.size() != dim) {
    throw InputError("bounds", fmt::format("`bounds`: {} needs {} values (lo,hi per variable: {}), got {}",
                                           controller_name(c.controller), 2 * dim,
                                           dim == 3 ? "kp,ki,kd" : "kp,ki,kd,lambda,mu", c.lower.size() + c.upper.size()));
  }
  const std::vector<std::string> var(kVariableNames.begin(), kVariableNames.end());
  // The gains are the scale parameters of both layouts (optim::Nsga2Options::log_share); a
  // configuration that names none draws all three.
  if (c.nsga2.log_variables.empty()) c.nsga2.log_variables = {0, 1, 2};
  for (const std::size_t j : c.nsga2.log_variables) {
    if (j >= kGainCount) throw InputError("log_variables", fmt::format("`log_variables`: {} is not a gain (kp, ki, kd)", j));
  }
  optim::validate_bounds(c.lower, c.upper, var);
  // What the design core can evaluate: no negative gain or order, orders at most 2.
  for (std::size_t j = 0; j < dim; ++j) {
    if (c.lower[j] < 0.0) throw InputError("bounds", fmt::format("`bounds`: {} must be >= 0", var[j]));
    if (j >= 3 && c.upper[j] > 2.0) throw InputError("bounds", fmt::format("`bounds`: {} must stay within [0, 2]", var[j]));
  }
  if (c.discrete && dim == 5) {
    if (c.upper[3] > 1.0) {
      throw InputError("bounds", fmt::format("`bounds`: `discrete` realises lambda in [0, 1] (one integrator), got "
                                             "upper bound {}", c.upper[3]));
    }
    if (c.upper[4] >= 2.0) {
      throw InputError("bounds", fmt::format("`bounds`: `discrete` realises mu in [0, 2) (one differentiator), got "
                                             "upper bound {}", c.upper[4]));
    }
  }
  if (c.discrete) {
    realize::validate(*c.discrete);
    realize::validate_band_below_nyquist(c.eval.approx.wh_rad_s, c.discrete->ts_s);
    if (c.eval.approx.method != design::Approx::oustaloup) {
      throw InputError("approx", "`discrete` realises the Oustaloup (FOMCON) approximation");
    }
    if (!c.eval.approx.split_integer) {
      throw InputError("split_integer", "`discrete` needs the integer split (drop `!split_integer`)");
    }
  }
  if (c.objectives == ObjectiveSet::wgc_pm_noise && !c.discrete) {
    throw InputError("objectives", "`objectives` wgc,pm,noise needs `discrete`: the noise gain is a property of the "
                                   "realised controller");
  }
  if (c.archive_size == 1) {
    throw InputError("archive_size", "`archive_size` must be 0 (final population's front) or >= 2");
  }
  if (c.restarts < 1) throw InputError("restarts", "`restarts` must be >= 1");
  if (c.restart_operators.size() > c.restarts) {
    throw InputError("restart_operators", fmt::format("`restart_operators` lists {} operator sets for {} `restarts`",
                                                      c.restart_operators.size(), c.restarts));
  }
  for (const optim::OperatorSet set : c.restart_operators) {
    optim::Nsga2Options o = c.nsga2;
    o.operators = set;
    optim::validate(o);
  }
  if (c.restarts > 1 && c.archive_size == 0) {
    throw InputError("restarts", "`restarts` needs the archive (`archive_size` >= 2)");
  }
  if (c.refinement.rounds > 0 && c.archive_size == 0) {
    throw InputError("refinement.rounds", "`refinement.rounds` needs the archive (`archive_size` >= 2)");
  }
  optim::validate(c.refinement);
  const auto& k = c.constraints;
  if (k.max_ms && !(std::isfinite(*k.max_ms) && *k.max_ms > 1.0)) {
    throw InputError("constraints.max_ms", "`constraints.max_ms` must be finite and > 1");
  }
  if (k.min_gm_db && !std::isfinite(*k.min_gm_db)) {
    throw InputError("constraints.min_gm_db", "`constraints.min_gm_db` must be finite");
  }
  if (k.max_wgc_rad_s && !(std::isfinite(*k.max_wgc_rad_s) && *k.max_wgc_rad_s > 0.0)) {
    throw InputError("constraints.max_wgc_rad_s", "`constraints.max_wgc_rad_s` must be finite and > 0");
  }
  if (k.max_noise_gain) {
    if (!c.discrete) {
      throw InputError("constraints.max_noise_gain",
                       "`constraints.max_noise_gain` needs `discrete` (it is a property of the realised controller)");
    }
    if (!(std::isfinite(*k.max_noise_gain) && *k.max_noise_gain > 0.0)) {
      throw InputError("constraints.max_noise_gain", "`constraints.max_noise_gain` must be finite and > 0");
    }
  }
  if (k.step_test) {
    if (!c.discrete) {
      throw InputError("constraints.step_test",
                       "`constraints.step_test` needs `discrete` (the step is run on the realised controller)");
    }
    if (c.discrete->realization == realize::Realization::q31) {
      throw InputError("constraints.step_test",
                       "`constraints.step_test` runs the float32 and float64 realisations; Q31 is checked in PIL");
    }
  }
  design::validate(c.eval.approx);
  design::validate(c.plant);
  check_run_budget(c);
}

}  // namespace fopid::tune
