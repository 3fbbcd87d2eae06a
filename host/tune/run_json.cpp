#include "host/tune/run_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "common/hosted/step_criteria.hpp"
#include "host/design/fractional.hpp"
#include "host/tune/paper_table1.hpp"
#include "host/tune/tune_config.hpp"

#ifndef FOPID_VERSION
#define FOPID_VERSION "unknown"
#endif

namespace fopid::tune {

namespace {

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// finalise_config() has checked that each is a gain.
nlohmann::json log_gain_names(const std::vector<std::size_t>& variables) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::size_t j : variables) out.push_back(kVariableNames.at(j));
  return out;
}

}  // namespace

nlohmann::json run_json(const TuneConfig& c, const TuneResult& r) {
  using nlohmann::json;
  const auto& o = c.nsga2;
  json cfg = {
      {"controller", controller_name(c.controller)},
      {"rng", c.rng},
      {"seed", c.seed},
      {"operators", optim::operator_set_name(o.operators)},
      {"pop", o.population},
      {"gen", o.generations},
      {"threads", c.threads},
      {"objectives", to_string(c.objectives)},
      {"archive_size", c.archive_size},
      {"corners", o.corners},
      {"log_init", {{"share", o.log_share}, {"decades", o.log_decades}, {"gains", log_gain_names(o.log_variables)}}},
      {"restarts", c.restarts},
      {"refinement",
       {{"rounds", c.refinement.rounds},
        {"children_per_round", c.refinement.children_per_round},
        {"sigma_start", c.refinement.sigma_start},
        {"sigma_end", c.refinement.sigma_end},
        {"ends_share", c.refinement.ends_share},
        {"boundary_probability", c.refinement.boundary_probability},
        {"extension_share", c.refinement.extension_share},
        {"relative_share", c.refinement.relative_share},
        {"gap_share", c.refinement.gap_share},
        {"repair_share", c.refinement.repair_share},
        {"bisect_share", c.refinement.bisect_share},
        {"bisect_steps", c.refinement.bisect_steps},
        {"repair_edge_steps", c.refinement.repair_edge_steps}}},
      {"front", c.archive_size > 0 ? "external archive of every feasible non-dominated candidate evaluated, "
                                     "thinned by crowding distance to archive_size"
                                   : "feasible first front of the final population"},
      {"lower_bounds", c.lower},
      {"upper_bounds", c.upper},
      {"approx", design::to_string(c.eval.approx.method)},
      {"approx_description", design::describe(c.eval.approx)},
      {"order", c.eval.approx.order},
      {"band_rad_s", {c.eval.approx.wb_rad_s, c.eval.approx.wh_rad_s}},
      {"split_integer", c.eval.approx.split_integer},
      {"loop", design::to_string(c.eval.loop)},
      {"plant_file", c.plant_file},
      {"plant", design::plant_to_json(c.plant)},
      {"max_ms", optional_number(c.constraints.max_ms)},
      {"min_gm_db", optional_number(c.constraints.min_gm_db)},
      {"max_wgc_rad_s", optional_number(c.constraints.max_wgc_rad_s)},
      {"max_noise_gain", optional_number(c.constraints.max_noise_gain)},
      {"step_test", c.constraints.step_test ? hosted::to_json(*c.constraints.step_test) : nlohmann::json(nullptr)},
  };
  cfg["profile"] = hosted::to_json(c.profile);
  if (c.discrete) {
    const auto& d = *c.discrete;
    cfg["approx"] = "discrete";
    cfg["discrete"] = {
        {"ts_s", d.ts_s},
        {"realization", realize::to_string(d.realization)},
        {"method", realize::to_string(d.method)},
        {"prewarp_rad_s", d.prewarp_rad_s},
        {"rolloff_rad_s", d.rolloff_rad_s},
        {"delay_samples", d.delay_samples},
        {"error_full_scale", d.scaling.error_full_scale},
        {"command_full_scale", d.scaling.command_full_scale},
        {"limits", {d.limits.out_min, d.limits.out_max}},
        {"convention",
         "margins of the sampled loop as deployed: ZOH plant, delay_samples of computation delay, "
         "quantised coefficients; stability of the discrete closed loop (argument principle on the unit circle, "
         "eigenvalues where it is not conclusive)"}};
  }
  const auto uses = [&](optim::OperatorSet set) {
    return o.operators == set || std::find(c.restart_operators.begin(), c.restart_operators.end(), set) !=
                                     c.restart_operators.end();
  };
  if (!c.restart_operators.empty()) {
    json sets = json::array();
    for (const auto set : c.restart_operators) sets.push_back(optim::operator_set_name(set));
    cfg["restart_operators"] = sets;
  }
  if (uses(optim::OperatorSet::gamultiobj)) {
    cfg["cr"] = o.gamultiobj.crossover_fraction;
    cfg["elite"] = o.gamultiobj.elite_count;
    cfg["pareto_fraction"] = o.gamultiobj.pareto_fraction;
    cfg["mutation_scale"] = o.gamultiobj.mutation_scale;
    cfg["mutation_shrink"] = o.gamultiobj.mutation_shrink;
  }
  if (uses(optim::OperatorSet::canonical)) {
    cfg["crossover_probability"] = o.canonical.crossover_probability;
    cfg["eta_c"] = o.canonical.eta_c;
    cfg["eta_m"] = o.canonical.eta_m;
    cfg["mutation_probability"] = o.canonical.mutation_probability < 0.0
                                      ? 1.0 / static_cast<double>(c.lower.size())
                                      : o.canonical.mutation_probability;
  }
  json table1 = json::array();
  for (const auto& p : kPaperTable1) {
    if (p.fopid != (c.controller == design::ControllerKind::fopid)) continue;
    table1.push_back({{"id", p.id},
                      {"wgc_rad_s", p.wgc_rad_s},
                      {"pm_deg", p.pm_deg},
                      {"dominated_by_front", front_dominates(r.front, p.wgc_rad_s, p.pm_deg)}});
  }
  const double hv = r.hypervolume_per_generation.empty() ? 0.0 : r.hypervolume_per_generation.back();
  const std::string over = c.archive_size > 0 ? "external archive after each generation" : "feasible first front";
  const bool noise = c.objectives == ObjectiveSet::wgc_pm_noise;
  const json reference = noise ? json::array({0.0, 0.0, noise_reference(c)}) : json::array({0.0, 0.0});
  const std::string convention =
      noise ? "volume dominated in (wgc_rad_s, pm_deg, log10 noise_gain), wgc and pm maximised, noise gain minimised; "
              "reference (0 rad/s, 0 deg, noise gain " + fmt::format("{}", noise_reference(c)) +
                  " pu/pu); " + over + "; unit rad/s*deg*decade"
            : "area dominated in the (wgc_rad_s, pm_deg) plane, both maximised, reference (0, 0); " + over +
                  "; unit rad/s*deg";
  return json{
      {"tool", "fopid-tune tune"},
      {"versions", {{"fopid-tune", FOPID_VERSION}, {"compiler", __VERSION__}}},
      {"config", cfg},
      {"seed", c.seed},
      {"rng", c.rng},
      {"operators", optim::operator_set_name(o.operators)},
      {"wall_time_s", r.wall_time_s},
      {"evaluations", r.evaluations},
      {"step_runs", r.step_runs},
      {"front_size", r.front.size()},
      {"hypervolume",
       {{"final", hv},
        {"front_reevaluated", front_hypervolume(r.front, c)},
        {"reference", reference},
        {"convention", convention},
        {"per_generation", r.hypervolume_per_generation}}},
      {"paper_table1", table1},
  };
}

}  // namespace fopid::tune
