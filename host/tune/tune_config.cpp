#include "host/tune/tune_config.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <numbers>

#include "host/design/input_error.hpp"
#include "host/optim/make_random_source.hpp"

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

std::string finalise_config(TuneConfig& c) {
  const auto& names = optim::random_source_names();
  if (std::find(names.begin(), names.end(), c.rng) == names.end()) {
    return fmt::format("--rng: unknown source '{}' (henon, logistic, prng)", c.rng);
  }
  if (c.nsga2.population < 4) return fmt::format("--pop must be >= 4 (got {})", c.nsga2.population);
  if (c.nsga2.generations < 1) return "--gen must be >= 1";
  if (c.nsga2.operators == optim::OperatorSet::gamultiobj &&
      c.nsga2.gamultiobj.elite_count >= c.nsga2.population) {
    return fmt::format("--elite ({}) must be smaller than --pop ({})",
                       c.nsga2.gamultiobj.elite_count, c.nsga2.population);
  }
  const double cr = c.nsga2.gamultiobj.crossover_fraction;
  if (!(cr >= 0.0 && cr <= 1.0)) return fmt::format("--cr must be in [0, 1] (got {})", cr);
  const double pf = c.nsga2.gamultiobj.pareto_fraction;
  if (!(pf > 0.0 && pf <= 1.0)) return fmt::format("--pareto-fraction must be in (0, 1] (got {})", pf);
  if (c.threads < 1 || c.threads > 256) return "--threads must be in 1..256";
  if (c.lower.empty() && c.upper.empty()) {
    c.lower = default_lower(c.controller);
    c.upper = c.discrete ? default_upper_discrete(c.controller) : default_upper(c.controller);
  }
  const std::size_t dim = c.controller == design::ControllerKind::pid ? 3 : 5;
  if (c.lower.size() != dim || c.upper.size() != dim) {
    return fmt::format("--bounds: {} needs {} values (lo,hi per variable: {}), got {}",
                       controller_name(c.controller), 2 * dim,
                       dim == 3 ? "kp,ki,kd" : "kp,ki,kd,lambda,mu", c.lower.size() + c.upper.size());
  }
  const char* var[] = {"kp", "ki", "kd", "lambda", "mu"};
  for (std::size_t j = 0; j < dim; ++j) {
    if (!std::isfinite(c.lower[j]) || !std::isfinite(c.upper[j])) {
      return fmt::format("--bounds: {} bounds are not finite", var[j]);
    }
    if (c.lower[j] > c.upper[j]) {
      return fmt::format("--bounds: {} bounds are reversed ({} > {})", var[j], c.lower[j], c.upper[j]);
    }
    if (c.lower[j] < 0.0) return fmt::format("--bounds: {} must be >= 0", var[j]);
    if (j >= 3 && c.upper[j] > 2.0) return fmt::format("--bounds: {} must stay within [0, 2]", var[j]);
  }
  if (c.discrete && dim == 5) {
    if (c.upper[3] > 1.0) {
      return fmt::format("--bounds: --approx discrete realises lambda in [0, 1] (one integrator), got "
                         "upper bound {}", c.upper[3]);
    }
    if (c.upper[4] >= 2.0) {
      return fmt::format("--bounds: --approx discrete realises mu in [0, 2) (one differentiator), got "
                         "upper bound {}", c.upper[4]);
    }
  }
  if (c.discrete) {
    const auto& d = *c.discrete;
    if (!std::isfinite(d.ts_s) || !(d.ts_s > 0.0)) return fmt::format("--ts must be > 0 (got {})", d.ts_s);
    const double nyquist_rad_s = std::numbers::pi / d.ts_s;
    if (c.eval.approx.wh_rad_s >= nyquist_rad_s) {
      return fmt::format("--band: upper edge {} rad/s is at or beyond Nyquist pi/Ts = {:.6g} rad/s",
                         c.eval.approx.wh_rad_s, nyquist_rad_s);
    }
    if (c.eval.approx.method != design::Approx::oustaloup) {
      return "--approx discrete realises the Oustaloup (FOMCON) approximation";
    }
    if (!c.eval.approx.split_integer) return "--approx discrete needs the integer split (drop --no-split)";
  }
  if (c.archive_size == 1) return "--archive must be 0 (final population's front) or >= 2";
  if (c.restarts < 1) return "--restarts must be >= 1";
  if (c.restarts > 1 && c.archive_size == 0) return "--restarts needs the archive (--archive >= 2)";
  if (c.refinement.rounds > 0 && c.archive_size == 0) return "--refine needs the archive (--archive >= 2)";
  if (const auto msg = optim::check_options(c.refinement); !msg.empty()) return "--refine-sigma: " + msg;
  const auto& k = c.constraints;
  if (k.max_ms && !(std::isfinite(*k.max_ms) && *k.max_ms > 1.0)) return "--max-ms must be finite and > 1";
  if (k.min_gm_db && !std::isfinite(*k.min_gm_db)) return "--min-gm-db must be finite";
  if (k.max_wgc_rad_s && !(std::isfinite(*k.max_wgc_rad_s) && *k.max_wgc_rad_s > 0.0)) {
    return "--max-wgc must be finite and > 0";
  }
  if (k.max_noise_gain) {
    if (!c.discrete) return "--max-noise-gain needs --approx discrete (it is a property of the realised controller)";
    if (!(std::isfinite(*k.max_noise_gain) && *k.max_noise_gain > 0.0)) return "--max-noise-gain must be finite and > 0";
  }
  try {
    design::validate(c.eval.approx);
    design::validate(c.plant);
  } catch (const design::InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace fopid::tune
