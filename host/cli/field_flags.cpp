#include "host/cli/field_flags.hpp"

#include <map>

namespace fopid::cli {

std::string flag_of(const std::string& field) {
  static const std::map<std::string, std::string> flags{
      // design (approximation, plant)
      {"approx", "--approx"},
      {"order", "--order"},
      {"band", "--band"},
      {"split_integer", "--no-split"},
      {"!split_integer", "--no-split"},  // a message's "`!split_integer`": the split turned off
      {"gains", "--gains"},
      {"batch", "--batch"},
      {"front", "--from"},
      // optim (NSGA-II and front refinement)
      {"population", "--pop"},
      {"generations", "--gen"},
      {"gamultiobj.elite_count", "--elite"},
      {"gamultiobj.crossover_fraction", "--cr"},
      {"gamultiobj.pareto_fraction", "--pareto-fraction"},
      {"log_share", "--log-init"},
      {"refinement.rounds", "--refine"},
      {"refinement.sigma_start", "--refine-sigma"},
      {"refinement.sigma_end", "--refine-sigma"},
      {"refinement.extension_share", "--refine-extend"},
      {"refinement.ends_share", "--refine-ends"},
      {"refinement.relative_share", "--refine-relative"},
      {"refinement.repair_share", "--refine-repair"},
      {"refinement.bisect_share", "--refine-bisect"},
      {"refinement.bisect_steps", "--refine-bisect-steps"},
      {"refinement.repair_edge_steps", "--refine-repair-edge"},
      {"refinement.gap_share", "--refine-gaps"},
      {"refinement.children_per_round", "--pop"},
      {"bounds", "--bounds"},
      // tune
      {"rng", "--rng"},
      {"threads", "--threads"},
      {"archive_size", "--archive"},
      {"restarts", "--restarts"},
      {"objectives", "--objectives"},
      {"restart_operators", "--operators"},
      {"seeds", "--seeds"},
      {"discrete", "--approx discrete"},
      {"constraints.max_ms", "--max-ms"},
      {"constraints.min_gm_db", "--min-gm-db"},
      {"constraints.max_wgc_rad_s", "--max-wgc"},
      {"constraints.max_noise_gain", "--max-noise-gain"},
      {"constraints.step_test", "--step-test"},
      // realize (the deployed controller) and emit
      {"ts_s", "--ts"},
      {"realization", "--realization"},
      {"prewarp_rad_s", "--prewarp"},
      {"rolloff_rad_s", "--rolloff"},
      {"delay_samples", "--delay"},
      {"scaling.error_full_scale", "--error-fs"},
      {"scaling.command_full_scale", "--command-fs"},
      {"limits", "--limits"},
      {"name", "--name"},
      // simulate
      {"duration_s", "--duration"},
      {"setpoint_rate_pu_s", "--setpoint-rate"},
      {"field_limits", "--field-limits"},
      {"noise_std_pu", "--sensor-noise"},
      {"derivative", "--derivative"},
      {"profile", "--profile"},
      // evaluate --plot and report (the step of the pictures)
      {"step.duration_s", "--plot-duration"},
      {"step.dt_s", "--ts"},
  };
  const auto it = flags.find(field);
  return it != flags.end() ? it->second : std::string();
}

std::string in_flag_terms(const hosted::InputError& error) {
  const std::string message = error.what();
  std::string out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t open = message.find('`', from);
    const std::size_t close = open == std::string::npos ? open : message.find('`', open + 1);
    if (close == std::string::npos) {
      out += message.substr(from);
      break;
    }
    const std::string field = message.substr(open + 1, close - open - 1);
    const std::string flag = flag_of(field);
    out += message.substr(from, open - from) + (flag.empty() ? field : flag);
    from = close + 1;
  }
  const std::string flag = flag_of(error.field());
  if (flag.empty() || out.find(flag) != std::string::npos) return out;
  return flag + ": " + out;
}

}  // namespace fopid::cli
